"""The wave height along the tank, factor by factor (docs/method.md, height along the tank).

A wave run's height at x = 3L is the product of three factors, each measured here on its own:

1. **The paddle.** The first-harmonic stroke S actually driven (``paddle_x``, fitted with a
   slow quadratic beside the harmonics) times the piston's linear transfer function
   Q(k0 d) is the height linear theory gives for that stroke. ``H_still`` is the mean
   first-harmonic height of the gauges in still water past the near field: 0.5-1 L from the
   paddle in waves alone; in the current scenes from 0.4 m to 0.1 m before the opening nearer
   the paddle (0.4-0.7 m in the Umeyama scenes), where the current has not yet started.
2. **The change onto the current.** ``H_on`` is the height on the current extrapolated back
   to the middle of the opening from the exponential fit over the gauges 0.7 m or more past
   the opening (to 4.5 m); growth = H_on / H_still - 1. Its theory is wave action with the
   current measured at the stations on the current, over that at the stations upstream of
   the opening (the flow into the opening reaches a little upstream): the cosh 2kz-weighted
   mean of the time-mean velocity profile, the current a linear wave feels to first order in
   its shear. The still-water decay over the 0.4-0.5 m between the still gauges and the
   middle of the opening (about a third of a wavelength) is in that ratio;
   ``still_to_opening_L`` is that distance in still-water wavelengths, and the waves table
   divides it out with the still-water decay of the same dp (``growth_less_still_decay``).
3. **The decay on the current**: 1 - exp(slope L) of that fit, against the decay in still
   water at the same resolution (the wave-alone run's fit over 0.9-4.5 m).

An outlet that the waves cross before 3L takes their orbital kinetic energy down with the
current it draws out of the tank, which wave action on a uniform current has no bed to lose
(``outlet_kinetic_share``); ``growth_theory_less_outlet`` is wave action less it.

The incident height comes from the three-gauge split (``reflection``) over each gauge and its
next two (its two before where the next two cross the opening), with the wavenumbers of the
local current, and belongs to the middle of the three. The opening sends a few per cent of
the height back (``sph.analysis.transition``), so the still gauges' own heights swing by as
much along the standing pattern; the split takes it out, and ``Kr_before_opening`` is what
it measured, beside the linear theory's reflection off the measured current's transition.
"""
from __future__ import annotations

import json
import math
import re

import numpy as np

from .. import theory
from .transition import current_transition, transition_over_profile
from .waves import gauge_harmonics, harmonic_fit, reflection

STATION = re.compile(r"^s(?P<x>[0-9.]+)_z(?P<z>[0-9.]+)$")


def cosh_weighted_mean(z, u, k):
    """The cosh 2kz-weighted mean of a profile u(z), z above the bed: the current that a
    linear wave of wavenumber k feels in a weakly sheared flow (Kirby and Chen 1989, first
    order in the shear)."""
    z = np.asarray(z, float)
    u = np.asarray(u, float)
    ok = np.isfinite(u)
    w = np.cosh(2.0 * k * z[ok])
    return float(np.sum(w * u[ok]) / np.sum(w))


def stations(ds):
    """The profile stations (probes named s<x>_z<z>, and the 3L profile u_z<z>): (x, the
    probes' columns from the bed up), by x."""
    px = ds["probe_x"].values
    pz = ds["probe_z"].values
    groups = {}
    for i, pid in enumerate(map(str, ds["probe"].values)):
        if STATION.match(pid) or pid.startswith("u_z"):
            groups.setdefault(round(float(px[i]), 6), []).append(i)
    return [(x, sorted(cols, key=lambda i: pz[i])) for x, cols in sorted(groups.items())]


def station_currents(ds, t0, t1, k):
    """Per station (``stations``): x, the depth mean and the cosh 2kz-weighted mean of the
    time-mean u over [t0, t1]."""
    t = ds["time"].values
    m = (t >= t0) & (t <= t1)
    pz = ds["probe_z"].values
    rows = []
    for x, cols in stations(ds):
        u = np.nanmean(ds["u"].values[m][:, cols], axis=0)
        rows.append({"x": x, "z": pz[cols].tolist(), "u": u.tolist(),
                     "U_depth_mean": float(np.nanmean(u)),
                     "U_weighted": cosh_weighted_mean(pz[cols], u, k)})
    return rows


def opening_length(ds):
    """The current's opening along the bed, D / sin(theta) in whole columns of dp [m]."""
    c = json.loads(ds.attrs["scene_config_json"])["parts"]["current"]
    dp = float(ds.attrs["dp_m"])
    return round(c["D"] / math.sin(math.radians(c["theta_deg"])) / dp) * dp


def paddle_stroke(ds, T, t0, t1):
    """The first-harmonic stroke 2 |B_1| of the paddle over [t0, t1] [m]."""
    t = ds["time"].values
    m = (t >= t0) & (t <= t1)
    _, B = harmonic_fit(t[m], ds["paddle_x"].values[m], 2 * math.pi / T, slow_degree=2)
    return 2.0 * abs(B[0])


def outlet_kinetic_share(omega, d, U, growth, g=9.81):
    """The share of the still reach's wave energy flux E c_g that an opening drawing the
    current U out through the bed under the waves takes down with it: the mean orbital
    kinetic energy at the bed, rho u_b^2 / 4 (linear, u_b = (H / 2) sigma / sinh kd on the
    current, H = (1 + growth) H_still), carried down at the opening's flux |U| d, over
    rho g H_still^2 c_g0 / 8. Independent of H (docs/notes/wave-current-factors.md, the
    opening the current leaves by)."""
    k = theory.wavenumber(omega, d, U, g)
    sigma = omega - k * U
    cg0 = theory.group_velocity_relative(theory.wavenumber(omega, d, 0.0, g), d, g)
    return ((1.0 + growth) ** 2 * sigma ** 2 * abs(U) * d
            / (2.0 * g * math.sinh(k * d) ** 2 * cg0))


def along_tank(ds, T, d, U=0.0, H_target=None, g=9.81):
    """Heights along the tank and the three factors of the module docstring."""
    omega = 2 * math.pi / T
    k0 = theory.wavenumber(omega, d, 0.0, g)
    L0 = 2 * math.pi / k0
    has_current = "current_x_inlet" in ds.attrs
    rows = [r for r in gauge_harmonics(ds, T, d, U, g=g) if np.isfinite(r["H1"])]
    rows.sort(key=lambda r: r["x"])
    xs = np.array([r["x"] for r in rows])
    # the current at the stations, over the window of the 3L gauge
    g3 = next((r for r in rows if r["gauge"] == "g_3L"), rows[-1])
    kU = theory.wavenumber(omega, d, U, g)
    st = station_currents(ds, g3["t0"], g3["t1"], kU) if has_current else []
    if st:
        sx = np.array([s["x"] for s in st])
        sU = np.array([s["U_weighted"] for s in st])
        U_at = lambda x: float(np.interp(x, sx, sU))  # noqa: E731
    else:
        U_at = lambda x: 0.0  # noqa: E731
    # incident height: three-gauge split over each gauge and its next two, where the three
    # lie within 0.6 m of each other and on one side of the opening (or its far edge)
    if has_current:
        x_open = min(float(ds.attrs["current_x_inlet"]), float(ds.attrs["current_x_outlet"]))
        edges = (x_open, x_open + opening_length(ds))
    else:
        x_open, edges = math.nan, ()
    side = lambda x: sum(x >= e for e in edges)  # noqa: E731
    t = ds["time"].values
    ids = list(map(str, ds["gauge"].values))
    for i, r in enumerate(rows):
        r["U_local"] = U_at(r["x"])
        r["H_incident"] = math.nan
        # the gauge and its next two; failing that (the last gauges before the opening or
        # the tank's end), the gauge and its two before
        for trio in (rows[i:i + 3], rows[max(i - 2, 0):i + 1]):
            if (len(trio) < 3 or trio[2]["x"] - trio[0]["x"] > 0.6
                    or len({side(q["x"]) for q in trio}) > 1):
                continue
            t0 = max(q["t0"] for q in trio)
            t1 = min(q["t1"] for q in trio)
            if t1 - t0 < 2 * T - 1e-9:
                continue
            msk = (t >= t0) & (t <= t1)
            B = [harmonic_fit(t[msk], ds["eta"].values[msk, ids.index(q["gauge"])],
                              omega)[1][0] for q in trio]
            Ul = float(np.mean([U_at(q["x"]) for q in trio]))
            split = reflection([q["x"] for q in trio], B, omega, d, Ul, g)
            r["H_incident"], r["Kr"] = split["H_incident"], split["Kr"]
            r["U_incident"] = Ul
            r["x_incident"] = float(np.mean([q["x"] for q in trio]))
            r["x_trio"] = (trio[0]["x"], trio[2]["x"])
            break
    # each incident height belongs to the middle of its three gauges (a trio used twice
    # counts twice)
    Hinc = np.array([r["H_incident"] for r in rows])
    H1 = np.array([r["H1"] for r in rows])
    ok = np.isfinite(Hinc)
    Huse = np.where(ok, Hinc, H1)
    xuse = np.array([r.get("x_incident", r["x"]) for r in rows])
    # 1. the paddle
    if has_current:
        still = (min(0.5 * L0, x_open - 0.4), min(L0, x_open - 0.1))
    else:
        still = (0.5 * L0, L0)
    ms = (xuse >= still[0] - 1e-9) & (xuse <= still[1] + 1e-9)
    if ms.sum() == 0:  # a run too short for the still gauges' windows: no factors
        H_still, S, x_still = math.nan, math.nan, math.nan
    else:
        H_still = float(np.mean(Huse[ms]))
        x_still = float(np.mean(xuse[ms]))
        srows = [r for r, k in zip(rows, ms) if k]
        S = paddle_stroke(ds, T, max(r["t0"] for r in srows), min(r["t1"] for r in srows))
    Q = theory.piston_transfer(k0, d)
    paddle_H = float(ds.attrs.get("paddle_H", math.nan))
    out = {
        "x_still_m": list(still), "x_still_mean_m": x_still, "H_still_m": H_still,
        "stroke_m": S,
        "H_linear_for_stroke_m": S * Q,
        "H_still_rel_error": H_still / (S * Q) - 1.0,
        "stroke_rel_to_law": S * Q / paddle_H - 1.0 if math.isfinite(paddle_H) else math.nan,
        "paddle_H_m": paddle_H,
    }
    # 2. and 3. on the current
    fen_k = theory.wavenumber(omega, d, U, g)
    L_cur = 2 * math.pi / fen_k
    if has_current:
        x_ref = x_open + 0.5 * opening_length(ds)
        mc = (xuse >= x_open + 0.7 - 1e-9) & (xuse <= 4.5)
        if mc.sum() >= 2:
            slope, icpt = np.polyfit(xuse[mc], np.log(Huse[mc]), 1)
        else:
            slope, icpt = math.nan, math.nan
        H_on = float(math.exp(icpt + slope * x_ref))
        on = [s for s in st if x_open + 0.7 - 1e-9 <= s["x"] <= 4.5]
        U_w = float(np.mean([s["U_weighted"] for s in on])) if on else U
        U_dm = float(np.mean([s["U_depth_mean"] for s in on])) if on else U
        # the still water is not quite still: the flow into the opening reaches upstream
        off = [s for s in st if s["x"] < x_open]
        U_s = float(np.mean([s["U_weighted"] for s in off])) if off else 0.0
        ratio = (theory.wave_action_ratio(omega, d, U_w, g)
                 / theory.wave_action_ratio(omega, d, U_s, g))
        # the same change over an abrupt step, with its reflection: the non-WKB bound; and
        # the reflection off the measured current's transition, against the reflection the
        # still gauges see (past the paddle's near field, short of the opening)
        step = current_transition(omega, d, U_s, U_w, 0.0, g)
        ramp = (transition_over_profile(omega, d, sx, sU, g) if len(st) >= 2
                else {"reflection": math.nan})
        kr = {r["x_trio"]: r["Kr"] for r in rows
              if "Kr" in r and r["x_trio"][0] >= 0.3 - 1e-9 and r["x_trio"][1] < x_open}
        kr = list(kr.values())
        # an outlet between the still gauges and 3L (the opposing current's near opening)
        x_out = float(ds.attrs["current_x_outlet"])
        f_out = (outlet_kinetic_share(omega, d, U_w, ratio - 1.0, g)
                 if x_out < g3["x"] else 0.0)
        out.update({
            "outlet_kinetic_share": f_out,
            "growth_theory_less_outlet": ratio * math.sqrt(1.0 - f_out) - 1.0,
            "x_ref_m": x_ref, "H_on_m": H_on,
            "growth_onto_current": H_on / H_still - 1.0,
            "still_to_opening_L": (x_ref - x_still) / L0,
            "growth_theory": ratio - 1.0, "U_still_weighted_m_s": U_s,
            "growth_theory_abrupt_step": step["H_ratio"] - 1.0,
            "Kr_before_opening": float(np.mean(kr)) if kr else math.nan,
            "Kr_theory_transition": ramp["reflection"],
            "growth_theory_nominal_U": theory.wave_action_ratio(omega, d, U, g) - 1.0,
            "U_weighted_m_s": U_w, "U_depth_mean_m_s": U_dm,
            "decay_on_current_per_wavelength": 1.0 - math.exp(slope * L_cur),
        })
    # the wave action flux H^2 (c_g + U) / sigma of each incident height at its trio's
    # current, over its mean at the still gauges: flat where the waves keep their action,
    # falling at the decay, and a step where the transition takes action away. Wave action
    # keeps H / wave_action_ratio(U) fixed, so the flux goes as its square.
    flux = np.array([(h / theory.wave_action_ratio(omega, d, r.get("U_incident", r["U_local"]),
                                                   g)) ** 2 for h, r in zip(Huse, rows)])
    flux_still = float(np.mean(flux[ms])) if ms.sum() else math.nan
    out["gauges"] = [{"gauge": r["gauge"], "x": r["x"], "H1": r["H1"],
                      "H_incident": r["H_incident"], "x_incident": r.get("x_incident", r["x"]),
                      "Kr": r.get("Kr", math.nan), "U_local": r["U_local"],
                      "action_flux_rel": float(f / flux_still)}
                     for r, f in zip(rows, flux)]
    out["stations"] = st
    if H_target is not None:
        out["H_target_m"] = float(H_target)
        # waves alone: the worst gauge from 0.5 L to 3L against the target (its incident
        # height where it has one); on a current the target holds only past the opening
        sel = (xs >= 0.5 * L0 - 0.02) & (xs <= 3.0 * L0 + 0.02)   # the gauges' own x
        out["H_gauge_max_rel_error_05L_3L"] = (
            float(np.max(np.abs(Huse[sel] / H_target - 1.0)))
            if sel.any() and not has_current else math.nan)
    return out


def less_still_decay(growth, decay_still_per_L, still_to_opening_L):
    """The change onto the current with the still-water decay between the still gauges and
    the middle of the opening divided out: the still height carried to the opening at the
    still-water decay per wavelength of the same dp. Scalars or arrays alike."""
    return (1.0 + growth) / (1.0 - decay_still_per_L) ** still_to_opening_L - 1.0


def still_decay_by_dp(records):
    """{dp: decay per wavelength} of the wave runs without a current, from the rows of the
    waves table (dicts with ``dp_m``, ``decay_per_wavelength``, optional ``U_m_s`` and
    ``run``): the run named ``wave_alone`` where a dp has several, and no non-finite value."""
    out = {}
    for x in sorted(records, key=lambda x: x.get("run") != "wave_alone"):
        dec = x.get("decay_per_wavelength")
        if x.get("U_m_s", 0.0) == 0.0 and dec is not None and math.isfinite(dec):
            out.setdefault(x["dp_m"], dec)
    return out


def theory_curve(x, stations, H_still, U_still, omega, d, g=9.81):
    """Wave action from the measured still height with the measured local current, no decay:
    H(x) = H_still ratio(U_weighted(x)) / ratio(U_still)."""
    x = np.asarray(x, float)
    if not stations:
        return np.full_like(x, H_still)
    sx = np.array([s["x"] for s in stations])
    sU = np.array([s["U_weighted"] for s in stations])
    r0 = theory.wave_action_ratio(omega, d, U_still, g)
    return np.array([H_still * theory.wave_action_ratio(omega, d, float(np.interp(xi, sx, sU)), g)
                     / r0 for xi in x])


def shear_work(ds, T, t0, t1, rho=1000.0, n_harm=2):
    """The work the waves do on the current's vertical shear, per station (``stations``),
    over [t0, t1]: the wave stress
    <u'w'>(z) = sum_n Re(U_n W_n*) / 2 of the harmonics n = 1..n_harm of u and w (fitted
    beside a slow quadratic), and Q = rho * int <u'w'> dU/dz dz over the probes' depths
    [W/m^2], the rate at which the waves give energy to the mean flow (positive: the waves
    lose it; the shear-production term of the wave energy balance, the part of the
    exchange with the current that wave action on a depth-uniform current leaves out)."""
    omega = 2 * math.pi / T
    t = ds["time"].values
    m = (t >= t0) & (t <= t1)
    pz = ds["probe_z"].values
    u = ds["u"].values[m]
    w = ds["w"].values[m]
    tm = t[m]
    rows = []
    for x, cols in stations(ds):
        z = pz[cols]
        U = np.empty(len(cols))
        uw = np.empty(len(cols))
        for a, c in enumerate(cols):
            U[a], Bu = harmonic_fit(tm, u[:, c], omega, n_harm=n_harm, slow_degree=2)
            _, Bw = harmonic_fit(tm, w[:, c], omega, n_harm=n_harm, slow_degree=2)
            uw[a] = 0.5 * float(np.sum((Bu * np.conj(Bw)).real))
        dU = np.gradient(U, z)
        rows.append({"x": x, "z": z.tolist(), "U": U.tolist(), "uw": uw.tolist(),
                     "Q_W_m2": float(rho * np.trapezoid(uw * dU, z))})
    return rows


def shear_work_share(rows, x_a, x_b, H, T, d, rho=1000.0, g=9.81):
    """The work of ``shear_work`` over x_a <= x <= x_b (trapezoid over the stations there)
    as a share of the energy flux of linear waves of height H in still water of depth d."""
    xs = np.array([r["x"] for r in rows])
    q = np.array([r["Q_W_m2"] for r in rows])
    s = (xs >= x_a) & (xs <= x_b)
    k = theory.wavenumber(2 * math.pi / T, d, 0.0, g)
    flux = rho * g * H * H / 8.0 * theory.group_velocity_relative(k, d, g)
    return float(np.trapezoid(q[s], xs[s]) / flux)
