"""Particle kinds (the ``kind`` variable of the output; ``flag_values``/``flag_meanings``).

Fluid particles carry the full WCSPH rates. Wall and paddle particles are dynamic boundary
particles (DBC, Dalrymple and Knio 2001): they obey continuity and the EOS, their motion is
prescribed; with physics.wall_boundary = extrapolated their pressure comes from the fluid
instead (core/walls.py). Buffer particles of the current generator have imposed velocity and pressure.
"""
# the values are the one source's (sph/core/physics.py), where the compiled loops read them
from .physics import BUFFER_IN, BUFFER_OUT, FLUID, PADDLE, WALL, WALL_IMPOSED

__all__ = ["FLUID", "WALL", "PADDLE", "BUFFER_IN", "BUFFER_OUT", "WALL_IMPOSED", "NAMES"]

NAMES = {
    FLUID: "fluid",
    WALL: "wall",
    PADDLE: "paddle",
    BUFFER_IN: "inlet_buffer",
    BUFFER_OUT: "outlet_buffer",
    WALL_IMPOSED: "wall_imposed_pressure",
}
