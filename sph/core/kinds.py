"""Particle kinds (the ``kind`` variable of the output; ``flag_values``/``flag_meanings``).

Fluid particles carry the full WCSPH rates. Wall and paddle particles are dynamic boundary
particles (DBC, Dalrymple and Knio 2001): they obey continuity and the EOS, their motion is
prescribed; with physics.wall_boundary = extrapolated their pressure comes from the fluid
instead (core/walls.py). Buffer particles of the current generator have imposed velocity and pressure.
"""
FLUID = 0
WALL = 1
PADDLE = 2
BUFFER_IN = 3
BUFFER_OUT = 4
WALL_IMPOSED = 5

NAMES = {
    FLUID: "fluid",
    WALL: "wall",
    PADDLE: "paddle",
    BUFFER_IN: "inlet_buffer",
    BUFFER_OUT: "outlet_buffer",
    WALL_IMPOSED: "wall_imposed_pressure",
}
