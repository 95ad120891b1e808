"""Scene configuration: the schema with defaults and ranges, loading, overrides, refusal.

A scene is a YAML mapping. Every key has a type, a default and an allowed range, all listed
in :data:`SCHEMA`; ``python -m sph keys`` prints them. A key that does not exist, a value of
the wrong type or a value outside its range is refused before anything runs, by a
:class:`ConfigError` that names the dotted key, the value and the allowed range.
"""
from __future__ import annotations

import json
from pathlib import Path

import yaml

from .keys import Bool, ConfigError, Dict, ListOf, Num, Str, default_of  # noqa: F401  (the types scenes are read with)


# ----------------------------------------------------------------------------- the schema
SCHEMA = Dict({
    "name": Str("scene", doc="scene label, used in output attributes"),
    "description": Str("", doc="what the scene is"),
    "reference": Str("", doc="literature reference of the setup"),
    "resolution": Dict({
        "dp": Num(0.01, 0.001, 0.1, lo_open=True, doc="particle spacing [m]"),
    }),
    "physics": Dict({
        "h_over_dp": Num(2.0, 1.2, 3.0,
                         doc="smoothing length h / dp (2.0: still water measured at rest; 2.5 "
                             "in the wave-alone scenes, fewer neighbours over-damp waves; "
                             "the slides' 1.7 drifts; docs/method.md)"),
        "kappa": Num(10.0, 5.0, 40.0, doc="c0 = kappa sqrt(g depth_ref)"),
        "depth_ref": Num(None, 0.0, 100.0, lo_open=True, nullable=True,
                         doc="depth for c0 [m]; null: the fluid block's depth"),
        "alpha": Num(0.01, 0.0, 1.0, doc="Monaghan artificial viscosity"),
        "wall_viscosity": Num(1.0, 0.0, 1.0,
                              doc="factor on alpha between fluid and walls/paddle (1: DBC "
                                  "default, near no-slip; 0: free-slip walls)"),
        "wall_boundary": Str("dynamic", choices=("dynamic", "extrapolated"),
                             doc="wall and paddle pressure: dynamic (DBC: the walls' own "
                                 "continuity and EOS) or extrapolated from the fluid with "
                                 "the hydrostatic term (Adami et al. 2012; docs/method.md, "
                                 "walls)"),
        "shifting": Num(0.0, 0.0, 1.0,
                        doc="particle shifting coefficient A: each step dr = -A h^2 grad C, "
                            "the normal part taken out near the free surface, u and rho "
                            "carried by a Taylor step (0: off; Lind et al. 2012; "
                            "docs/method.md, particle shifting)"),
        "shifting_every": Num(1, 1, 100, integer=True,
                              doc="shift every N steps, by N steps' shift (its cap too); the "
                                  "pair pass takes shifting's sums only in the step before "
                                  "a shift (docs/method.md, particle shifting)"),
        "wall_reflection": Bool(True,
                                doc="mirror a fluid particle that crossed a fixed wall's "
                                    "innermost layer back inside (counted in "
                                    "wall_reflections); false: pure DBC"),
        "eps": Num(0.5, 0.0, 1.0, doc="XSPH coefficient"),
        "xsph_continuity": Bool(False,
                                doc="continuity with the velocity particles drift with (u + "
                                    "XSPH), so that density follows particle spacing; "
                                    "false: u alone, the slides' form (it damps waves less "
                                    "and keeps the current's profile longer; "
                                    "docs/method.md, XSPH)"),
        "pair_pass": Str("symmetric", choices=("symmetric", "gather"),
                         doc="pair loop of the rates: symmetric (each pair once, terms to "
                             "both particles) or gather (each particle sums its own "
                             "neighbours, each pair twice); equal up to rounding"),
        "precision": Str("float64", choices=("float64", "mixed"),
                         doc="float64, or mixed: the pair pass's arithmetic in float32, "
                             "positions, time and the sums in float64 (docs/method.md, "
                             "precision; docs/notes/gpu.md)"),
        "gradient_correction": Num(0.0, 0.0, 1.0,
                                   doc="theta of the partial kernel gradient correction in "
                                       "the pressure term and continuity, B = I + theta w "
                                       "(M^-1 - I), w = 0 within 2h of a wall (0: off; "
                                       "docs/method.md, gradient correction)"),
        "correction_form": Str("reverse", choices=("reverse", "mean"),
                               doc="pair form of the correction: reverse, P_i B_j + P_j B_i "
                                   "(Zhang, Adams and Hu 2024), or mean, (P_i + P_j) "
                                   "((A_i + A_j)/2)^-1 with A = I + theta w (M - I)"),
        "correction_weight": Str("switch", choices=("switch", "taper"),
                                 doc="w of the correction: switch (1 where the kernel sum "
                                     ">= 0.98 and det M >= 0.05, else 0) or taper (det M / "
                                     "(det M + 0.3))"),
        "correction_lag": Bool(False,
                               doc="the correction's M and kernel sum from the last pair "
                                   "pass that took shifting's sums (up to shifting_every "
                                   "steps old) in place of the correction's own neighbour "
                                   "pass; needs gradient_correction > 0 (docs/method.md, "
                                   "gradient correction)"),
        "hydrostatic_split": Bool(False,
                                  doc="the pair sum of the pressure gradient on p - p_h(z), "
                                      "p_h from the still level, with the exact -grad p_h / "
                                      "rho added; ramped to the plain form from 3h to 2h "
                                      "below the still level (docs/method.md, "
                                      "hydrostatic split)"),
        "rho0": Num(1000.0, 500.0, 2000.0, doc="reference density [kg/m^3]"),
        "g": Num(9.81, 0.0, 50.0, doc="gravity [m/s^2]"),
        "cfl": Num(0.2, 0.0, 0.5, lo_open=True,
                   doc="CFL number of the variable step (0.5 in the wave and current scenes, "
                       "measured against 0.2: docs/notes/step-cost.md; the dam break and still "
                       "water keep 0.2; the Verlet integrator's stable bound is 0.3)"),
        "delta": Num(0.1, 0.0, 0.5,
                     doc="density diffusion coefficient (0: off, the slides' scheme; 0.1: "
                         "default, measured in still water; Molteni-Colagrossi with Fourtakas' hydrostatic correction)"),
        "shepard_every": Num(0, 0, 10000, integer=True,
                             doc="Shepard density filter interval in steps (0: off, the "
                                 "default: density diffusion replaces it; the slides: 30)"),
        "packing_surface_c": Num(0.9, 0.5, 1.0,
                                 doc="kernel sum under which a fluid particle counts as at the "
                                     "free surface for the packing relaxation"),
        "packing_tau": Num(0.0, 0.0, 1.0e4,
                           doc="relaxation time [s] of the interior density toward a uniform "
                               "kernel sum C = sum_j (m / rho_j) W_ij (0: off, the default): "
                               "rho_i *= 1 + (C_i - mean C) dt / tau where no particle within "
                               "2h has C < physics.packing_surface_c (docs/method.md, packing "
                               "relaxation: it keeps the current from stratifying)"),
        "packing_surface_tau": Num(0.0, 0.0, 1.0e4,
                                   doc="relaxation time [s] near the free surface (0: off): "
                                       "rho *= 1 + A dt / tau with A the mean C of the "
                                       "particle's row below the local top in its x bin, "
                                       "less that row's mean over the tank"),
        "packing_surface_bin": Num(0.25, 0.01, 100.0,
                                   doc="x bin of the near-surface packing relaxation [m]"),
        "packing_every": Num(10, 1, 10000, integer=True,
                             doc="steps between packing relaxations"),
        "integrator": Str("kdk", choices=("kdk", "verlet"),
                          doc="kdk: kick-drift-kick leapfrog; verlet: Verlet with an Euler "
                              "step every sync_every steps (DualSPHysics)"),
        "sync_every": Num(30, 1, 10000, integer=True,
                          doc="Verlet Euler step interval when the Shepard filter is off"),
    }),
    "tank": Dict({
        "length": Num(2.0, 0.0, 200.0, lo_open=True, doc="inner length [m], x = 0 .. length"),
        "height": Num(0.5, 0.0, 50.0, lo_open=True, doc="wall height above the bed [m]"),
        "wall_layers": Num(0, 0, 10, integer=True,
                           doc="layers of wall particles (0: ceil(2h/dp))"),
        "periodic": Bool(False,
                         doc="periodic in x with period tank.length: no side walls, the bed "
                             "and the cell list wrap (the fluid must fill the length, a "
                             "whole number of dp; no paddle, current or sponge; "
                             "docs/method.md, periodic domain)"),
    }),
    "fluid": Dict({
        "x0": Num(0.0, 0.0, 200.0, doc="fluid block start [m]"),
        "x1": Num(None, 0.0, 200.0, nullable=True, doc="fluid block end [m]; null: tank.length"),
        "depth": Num(0.3, 0.0, 50.0, lo_open=True,
                     doc="fluid block height = still water depth d [m]"),
        "lattice": Str("uniform", ("uniform", "hydrostatic"),
                       doc="initial fluid lattice: uniform (spacing dp, so the particles' "
                           "number density is rho0/m while their density is hydrostatic) "
                           "or hydrostatic (rows closer with depth, so that the number "
                           "density is rho/m: the kernel sum is 1 at every depth)"),
        "jitter": Num(0.0, 0.0, 0.3,
                      doc="random displacement of each fluid particle from its lattice "
                          "site, in x and in z, uniform within +- jitter dp (0: none; a "
                          "fixed seed, so runs repeat): a disordered start "
                          "(docs/method.md, particles)"),
    }),
    "run": Dict({
        "t_end": Num(1.0, 0.0, 1.0e5, lo_open=True, doc="simulated time [s]"),
        "probe_every": Num(0.01, 0.0, 100.0, lo_open=True, doc="probe sampling interval [s]"),
        "snapshot_every": Num(None, 0.0, 1.0e5, lo_open=True, nullable=True,
                              doc="particle snapshot interval [s]; null: none"),
        "progress_every": Num(10.0, 0.0, 1.0e5, doc="progress line interval, wall seconds"),
        "checkpoint_every": Num(300.0, 0.0, 1.0e5,
                                doc="checkpoint interval, wall seconds (0: none); "
                                    "'run --resume' continues from the last one"),
    }),
    "probes": Dict({
        "gauges": ListOf(Dict({"id": Str("g"), "x": Num(0.0, 0.0, 200.0)}),
                         doc="free-surface gauges at fixed x"),
        "points": ListOf(Dict({"id": Str("p"), "x": Num(0.0, -1.0, 200.0),
                               "z": Num(0.0, -1.0, 50.0)}),
                         doc="velocity and pressure probes at (x, z)"),
        "gauge_dz_over_dp": Num(0.25, 0.05, 1.0, doc="gauge scan step in dp"),
        "front": Bool(False, doc="record the surge-front position (largest fluid x)"),
    }),
})


# ----------------------------------------------------------------------------- helpers
def set_dotted(cfg: dict, dotted: str, value):
    """Set ``a.b.c = value`` in a nested mapping, creating sections as needed."""
    keys = dotted.split(".")
    d = cfg
    for k in keys[:-1]:
        if d.get(k) is None:
            d[k] = {}
        d = d[k]
        if not isinstance(d, dict):
            raise ConfigError(f"--set {dotted}: {k!r} is not a section")
    d[keys[-1]] = value


def parse_override(text: str):
    """``dotted.key=value`` with the value read as YAML (numbers, lists, null)."""
    if "=" not in text:
        raise ConfigError(f"--set expects dotted.key=value, got {text!r}")
    k, v = text.split("=", 1)
    return k.strip(), yaml.safe_load(v)


def _with_parts():
    """The schema with every registered part's section under ``parts``."""
    from .parts import REGISTRY
    SCHEMA.fields["parts"] = Dict({name: cls.schema for name, cls in REGISTRY.items()})
    return SCHEMA


def validate(raw: dict) -> dict:
    """Fill defaults, refuse unknown keys and out-of-range values, then check physics."""
    cfg = _with_parts().check("", raw)
    check_physics(cfg)
    return cfg


def check_physics(cfg: dict):
    """Checks that involve several keys (each message names the key and the limit)."""
    dp = cfg["resolution"]["dp"]
    t, f = cfg["tank"], cfg["fluid"]
    x1 = t["length"] if f["x1"] is None else f["x1"]
    if x1 > t["length"] + 1e-12:
        raise ConfigError(f"fluid.x1 = {x1} exceeds tank.length = {t['length']}")
    if f["x0"] >= x1:
        raise ConfigError(f"fluid.x0 = {f['x0']} must be < fluid.x1 = {x1}")
    if f["depth"] > t["height"]:
        raise ConfigError(f"fluid.depth = {f['depth']} exceeds tank.height = {t['height']}")
    for key, length in (("fluid.depth", f["depth"]), ("fluid.x1 - fluid.x0", x1 - f["x0"])):
        if length < 4 * dp:
            raise ConfigError(
                f"{key} = {length:g} m is under 4 particles at resolution.dp = {dp:g} m; "
                f"use dp <= {length / 4:g}")
    for i, g in enumerate(cfg["probes"]["gauges"]):
        if not 0.0 <= g["x"] <= t["length"]:
            raise ConfigError(f"probes.gauges[{i}].x = {g['x']} is outside the tank "
                              f"[0, {t['length']}]")
    if t.get("periodic"):
        for part in ("piston", "current", "sponge"):
            if cfg.get("parts", {}).get(part):
                raise ConfigError(f"parts.{part} cannot run in a periodic tank "
                                  f"(tank.periodic: true has no side walls)")
        for key in ("packing_tau", "packing_surface_tau"):
            if float(cfg["physics"][key]) > 0:
                raise ConfigError(f"physics.{key} cannot run in a periodic tank "
                                  f"(tank.periodic: true)")
        if f["x0"] != 0.0 or x1 != t["length"]:
            raise ConfigError(f"tank.periodic: the fluid must fill the tank's length "
                              f"(fluid.x0 = 0, fluid.x1 = null), got [{f['x0']}, {x1}]")
        n = t["length"] / dp
        if abs(n - round(n)) > 1e-6:
            raise ConfigError(f"tank.periodic: tank.length = {t['length']:g} m must be a whole "
                              f"number of resolution.dp = {dp:g} m (it is {n:.4g})")
        ph = cfg["physics"]
        if t["length"] < 5.0 * ph["h_over_dp"] * dp:
            raise ConfigError(f"tank.periodic: tank.length = {t['length']:g} m must be at least "
                              f"5 h = {5.0 * ph['h_over_dp'] * dp:g} m")
    ph = cfg["physics"]
    if ph["correction_lag"] and ph["gradient_correction"] == 0:
        raise ConfigError("physics.correction_lag = true needs physics.gradient_correction "
                          "in (0, 1] (it is 0: no correction to lag)")
    ids = [g["id"] for g in cfg["probes"]["gauges"]]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"probes.gauges: ids must be unique, got {ids}")
    ids = [p["id"] for p in cfg["probes"]["points"]]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"probes.points: ids must be unique, got {ids}")


def load_scene(path: str | Path, overrides: list[str] | tuple = (), **direct) -> dict:
    """Read a scene file, apply ``--set`` overrides and direct values, validate.

    ``direct`` maps dotted keys to values (``{"resolution.dp": 0.005}``); ``None`` values
    are ignored so that CLI options left out keep the scene's value.
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"scene file {str(path)!r} does not exist")
    with open(path) as fh:
        try:
            raw = yaml.safe_load(fh) or {}
        except yaml.YAMLError as e:
            raise ConfigError(f"{path}: not valid YAML: {e}") from None
    if not isinstance(raw, dict):
        raise ConfigError(f"{path}: a scene must be a mapping of sections")
    for text in overrides:
        k, v = parse_override(text)
        set_dotted(raw, k, v)
    for k, v in direct.items():
        if v is not None:
            set_dotted(raw, k, v)
    return validate(raw)


def describe_keys(node=None, prefix="") -> list[str]:
    """One line per key: dotted name, allowed range, default, doc."""
    node = _with_parts() if node is None else node
    lines = []
    for name, sub in node.fields.items():
        key = f"{prefix}{name}"
        if isinstance(sub, Dict):
            lines += describe_keys(sub, key + ".")
        elif isinstance(sub, ListOf):
            lines.append(f"{key}: list ({sub.doc})")
            if isinstance(sub.item, Dict):
                lines += describe_keys(sub.item, key + "[].")
        else:
            lines.append(f"{key}: {sub.range_text()}, default {json.dumps(sub.default)}"
                         + (f" -- {sub.doc}" if sub.doc else ""))
    return lines
