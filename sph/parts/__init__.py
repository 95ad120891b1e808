"""Parts of a scene: each is one module with the same few hooks (docs/parts.md).

A part is listed under ``parts:`` in the scene; the solver calls the hooks of the parts
present, in a fixed order, and pays nothing for the parts a scene does not list.

Hooks (all optional; the base class does nothing):
  ``edit_particles(groups)``   change the tank's particle groups (cut openings, ...)
  ``particles()``              particles the part adds (paddle, buffers), or None
  ``attach(sim)``              called once the simulation's arrays exist
  ``before_forces(sim, t)``    impose kinematics before the rate pass
  ``add_forces(sim, t)``       add to the accelerations after the rate pass
  ``after_step(sim, t, dt)``   move or recycle particles after the update
  ``sample(sim)``              a dict of scalar series for probes.nc
Attributes: ``replaces_left_wall`` (bool), ``bed_x0`` (float or None), ``bed_holes``
(x ranges where the bed is open, so the solver's wall reflection leaves them alone).
"""
from __future__ import annotations


class Part:
    name = "part"
    replaces_left_wall = False
    bed_x0 = None
    bed_holes = ()

    def __init__(self, cfg, k):
        self.cfg = cfg
        self.k = k

    def edit_particles(self, groups):
        return groups

    def particles(self):
        return None

    def attach(self, sim):
        pass

    def before_forces(self, sim, t):
        pass

    def add_forces(self, sim, t):
        pass

    def after_step(self, sim, t, dt):
        pass

    def sample(self, sim):
        return {}

    def attrs(self):
        return {}


REGISTRY: dict = {}


def register(cls):
    REGISTRY[cls.name] = cls
    return cls


# the order the solver calls the parts' hooks in: the current's buffers are placed before
# the paddle's gauge reads the surface, the sponge acts last on the accelerations; a part
# not named here comes after these, in the order it registered
ORDER = ("current", "piston", "sponge")


def build_parts(cfg, k):
    """The parts a scene lists, in the solver's fixed order (:data:`ORDER`), whichever
    module a process imported first."""
    parts_cfg = cfg.get("parts") or {}
    names = sorted(REGISTRY, key=lambda n: (ORDER.index(n) if n in ORDER else len(ORDER),
                                            list(REGISTRY).index(n)))
    return [REGISTRY[n](cfg, k) for n in names if parts_cfg.get(n)]
