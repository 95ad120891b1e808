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


def build_parts(cfg, k):
    """The parts a scene lists, in the solver's fixed order (the registry's order)."""
    parts_cfg = cfg.get("parts") or {}
    return [cls(cfg, k) for name, cls in REGISTRY.items() if parts_cfg.get(name)]
