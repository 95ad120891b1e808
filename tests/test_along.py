"""The factors of the height along the tank (sph.analysis.along) on a synthetic run with
known answers: a paddle stroke, a still-water height, a growth onto a current and a decay."""
import json
import math

import numpy as np
import pytest
import xarray as xr

from sph import theory
from sph.analysis.along import along_tank, cosh_weighted_mean, less_still_decay, still_decay_by_dp
from sph.analysis.transition import current_transition, transition_over_profile

T, D, W_ = 1.0, 0.30, 2 * math.pi
X_OPEN, DP = 0.8, 0.01
CUR = {"D": 0.3, "theta_deg": 45.0}
OPEN_LEN = round(0.3 / math.sin(math.radians(45.0)) / DP) * DP


def synthetic_run(U, H0, growth, decay_per_L, stroke, paddle_H, shear=0.0, kr_still=0.0,
                  still_decay_per_L=0.0):
    """Gauges and station probes of a run whose waves have height H0 in still water (times
    (1 - still_decay_per_L) a wavelength from x = 0), that still height times (1 + growth) at
    the middle of the opening and decay_per_L a wavelength on a current U beyond."""
    t = np.arange(0.0, 30.0, 0.025)
    k0 = theory.wavenumber(W_, D, 0.0)
    k = theory.wavenumber(W_, D, U)
    L = 2 * math.pi / k
    x_ref = X_OPEN + 0.5 * OPEN_LEN
    xs = np.r_[np.round(np.arange(0.1, 1.51, 0.1), 2), np.arange(1.75, 3.8, 0.25), 4.119, 4.268]
    ids = [f"g_{x:.3f}" for x in xs]
    ids[-2] = "g_3L"
    eta = np.zeros((t.size, xs.size))
    for i, x in enumerate(xs):
        if x < X_OPEN:
            h, kk = H0 * (1 - still_decay_per_L) ** (x * k0 / (2 * math.pi)), k0
        elif x > X_OPEN + OPEN_LEN:
            h = (H0 * (1 - still_decay_per_L) ** (x_ref * k0 / (2 * math.pi)) * (1 + growth)
                 * (1 - decay_per_L) ** ((x - x_ref) / L))
            kk = k
        else:  # over the opening: no gauge's height is used there
            h, kk = H0 * (1 + 0.5 * growth), 0.5 * (k0 + k)
        eta[:, i] = 0.5 * h * np.cos(kk * x - W_ * t)
        if x < X_OPEN:  # the wave the opening sends back
            eta[:, i] += 0.5 * h * kr_still * np.cos(-k0 * x - W_ * t + 0.7)
    sx = np.array([0.3, 0.6, 1.5, 2.0, 2.5, 3.0, 3.5])
    zs = 0.03 * np.arange(1, 10)
    pids, px, pz, u = [], [], [], []
    for x in sx:
        for z in zs:
            pids.append(f"s{x:.2f}_z{z:.2f}")
            px.append(x)
            pz.append(z)
            u.append(0.0 if x < X_OPEN else U + shear * (z - 0.15))
    uu = np.tile(np.array(u)[None, :], (t.size, 1))
    paddle_x = 0.5 * stroke * np.sin(W_ * t) + 1e-4 * (t / 30.0) ** 2
    cfg = {"parts": {"current": dict(CUR, U=U)}}
    ds = xr.Dataset(
        {"eta": (("time", "gauge"), eta), "u": (("time", "probe"), uu),
         "paddle_x": (("time",), paddle_x)},
        coords={"time": t, "gauge": ids, "gauge_x": ("gauge", xs), "probe": pids,
                "probe_x": ("probe", np.array(px)), "probe_z": ("probe", np.array(pz))},
        # the near opening is the inlet of a following current, the outlet of an opposing one
        attrs={"current_x_inlet": X_OPEN if U > 0 else 6.9,
               "current_x_outlet": 6.9 if U > 0 else X_OPEN, "current_t0": 0.0,
               "dp_m": DP, "paddle_H": paddle_H, "scene_config_json": json.dumps(cfg)})
    return ds


@pytest.mark.parametrize("U", [0.08, -0.08])
def test_along_tank_recovers_each_factor(U):
    k0 = theory.wavenumber(W_, D, 0.0)
    Q = theory.piston_transfer(k0, D)
    stroke = 0.0200
    H0 = 1.03 * stroke * Q           # 3 % over linear theory for the stroke
    paddle_H = stroke * Q / 1.05     # the stroke 5 % over the law's
    r = along_tank(synthetic_run(U, H0, growth=0.07, decay_per_L=0.02, stroke=stroke,
                                 paddle_H=paddle_H), T, D, U)
    assert r["stroke_m"] == pytest.approx(stroke, rel=2e-3)
    assert r["H_still_rel_error"] == pytest.approx(0.03, abs=2e-3)
    assert r["stroke_rel_to_law"] == pytest.approx(0.05, abs=2e-3)
    assert r["growth_onto_current"] == pytest.approx(0.07, abs=2e-3)
    assert r["decay_on_current_per_wavelength"] == pytest.approx(0.02, abs=1e-3)
    assert r["U_weighted_m_s"] == pytest.approx(U, abs=1e-12)
    assert r["growth_theory"] == pytest.approx(theory.wave_action_ratio(W_, D, U) - 1, rel=1e-9)
    # an abrupt step sends a few per cent of the height back and passes a little less
    gap = r["growth_theory"] - r["growth_theory_abrupt_step"]
    assert 2e-4 < gap < 3e-3


@pytest.mark.parametrize("U", [0.08, -0.08])
def test_growth_less_still_decay_takes_out_the_decay_before_the_opening(U):
    k0 = theory.wavenumber(W_, D, 0.0)
    H0 = 0.02 * theory.piston_transfer(k0, D)
    ds = 0.03                                   # 3 % a wavelength in still water
    r = along_tank(synthetic_run(U, H0, 0.07, 0.01, 0.02, H0, still_decay_per_L=ds), T, D, U)
    # the still gauges' mean (0.4-0.7 m) to the middle of the opening (1.01 m), in L0
    gap = r["still_to_opening_L"]
    assert gap == pytest.approx((X_OPEN + 0.5 * OPEN_LEN - r["x_still_mean_m"]) * k0
                                / (2 * math.pi), rel=1e-12)
    assert 0.25 < gap < 0.45
    # the raw ratio carries that decay (about 1 %); divided out, the growth is the one made
    assert r["growth_onto_current"] < 0.07 - 5e-3
    assert less_still_decay(r["growth_onto_current"], ds, gap) == pytest.approx(0.07, abs=1e-3)


@pytest.mark.parametrize("U", [0.08, -0.08])
def test_action_flux_is_flat_when_the_change_is_wave_action(U):
    """Heights that change as wave action says and do not decay keep their action flux past
    the opening; a change 3 points short of it loses about twice that in flux (H^2)."""
    k0 = theory.wavenumber(W_, D, 0.0)
    H0 = 0.02 * theory.piston_transfer(k0, D)
    wa = theory.wave_action_ratio(W_, D, U) - 1.0
    for growth, expect in ((wa, 0.0), (wa - 0.03, ((1 + wa - 0.03) / (1 + wa)) ** 2 - 1)):
        r = along_tank(synthetic_run(U, H0, growth, 0.0, 0.02, H0), T, D, U)
        # still water short of the stations' ramp (0.6-1.5 m), and the current past it
        still = [q["action_flux_rel"] for q in r["gauges"] if q["x_incident"] <= 0.5]
        on = [q["action_flux_rel"] for q in r["gauges"] if q["x_incident"] >= 1.75]
        assert len(on) >= 8 and len(still) >= 3
        assert np.mean(on) / np.mean(still) - 1.0 == pytest.approx(expect, abs=1e-3)


def test_along_tank_reads_the_reflection_off_the_opening():
    k0 = theory.wavenumber(W_, D, 0.0)
    H0 = 0.02 * theory.piston_transfer(k0, D)
    clean = along_tank(synthetic_run(-0.08, H0, 0.1, 0.01, 0.02, H0), T, D, -0.08)
    r = along_tank(synthetic_run(-0.08, H0, 0.1, 0.01, 0.02, H0, kr_still=0.04), T, D, -0.08)
    assert clean["Kr_before_opening"] < 2e-3
    assert r["Kr_before_opening"] == pytest.approx(0.04, abs=1e-3)
    # the split keeps the incident height: the still height does not move with the reflection
    assert r["H_still_rel_error"] == pytest.approx(clean["H_still_rel_error"], abs=1e-3)
    # the theory's reflection off the stations' current: still to 0.6 m, -0.08 m/s from 1.5 m
    x = [s["x"] for s in r["stations"]]
    assert x[:3] == [0.3, 0.6, 1.5]
    ramp = transition_over_profile(W_, D, [0.6, 1.5], [0.0, -0.08])
    assert r["Kr_theory_transition"] == pytest.approx(ramp["reflection"], rel=1e-6)
    assert 1e-3 < ramp["reflection"] < current_transition(W_, D, 0.0, -0.08, 0.0)["reflection"]


def test_cosh_weighting_leans_to_the_surface():
    z = 0.03 * np.arange(1, 10)
    k = theory.wavenumber(W_, D, 0.0)
    assert cosh_weighted_mean(z, np.full(z.size, 0.08), k) == pytest.approx(0.08, rel=1e-12)
    u = 0.08 + 0.1 * (z - 0.15)                     # faster at the surface
    w = np.cosh(2 * k * z)
    assert cosh_weighted_mean(z, u, k) == pytest.approx(np.sum(w * u) / np.sum(w), rel=1e-12)
    assert cosh_weighted_mean(z, u, k) > np.mean(u) + 0.004


def test_still_decay_by_dp_takes_waves_alone_first_and_skips_currents_and_gaps():
    rows = [{"run": "wave_alone_cfl02", "dp_m": 0.01, "decay_per_wavelength": 0.0122},
            {"run": "wave_alone", "dp_m": 0.01, "decay_per_wavelength": 0.0116},
            {"run": "wave_opposing_current", "dp_m": 0.01, "U_m_s": -0.08,
             "decay_per_wavelength": 0.0115},
            {"run": "wave_alone_dp002", "dp_m": 0.02, "decay_per_wavelength": math.nan},
            {"run": "absorb", "dp_m": 0.02, "U_m_s": 0.0, "decay_per_wavelength": 0.0155},
            {"run": "wave_following_current_dp015", "dp_m": 0.015, "U_m_s": 0.08,
             "decay_per_wavelength": 0.017}]
    assert still_decay_by_dp(rows) == {0.01: 0.0116, 0.02: 0.0155}


def test_the_worst_gauge_from_half_a_wavelength_to_3L_against_the_target():
    """Waves alone: the largest |H / H_target - 1| over the gauges from 0.5 L to 3L, each by
    its incident height; a gauge before 0.5 L or past 3L does not count."""
    t = np.arange(0.0, 20.0, 0.025)
    k0 = theory.wavenumber(W_, D, 0.0)
    L0 = 2 * math.pi / k0
    xs = np.r_[0.2, np.round(np.arange(0.5, 3.01, 0.25), 2) * L0, 3.0 * L0 + 0.14, 3.0 * L0 + 0.7]
    H = np.full(xs.size, 0.0234) * (1 - 0.01) ** (xs / L0)   # 1 % a wavelength
    H[0] *= 1.10                       # before 0.5 L: not counted
    H[-1] *= 0.90                      # past 3L (and out of the 3L gauge's three): not counted
    eta = np.stack([0.5 * h * np.cos(k0 * x - W_ * t) for h, x in zip(H, xs)], axis=1)
    ids = [f"g_{i}" for i in range(xs.size)]
    ids[-3] = "g_3L"
    ds = xr.Dataset({"eta": (("time", "gauge"), eta),
                     "paddle_x": (("time",), 0.01 * np.sin(W_ * t))},
                    coords={"time": t, "gauge": ids, "gauge_x": ("gauge", xs)},
                    attrs={"dp_m": DP, "paddle_H": 0.0234, "scene_config_json": "{}"})
    r = along_tank(ds, T, D, 0.0, H_target=0.0234)
    want = 1 - (1 - 0.01) ** (xs[-3] / L0)     # the farthest counted gauge, the 3L one
    assert r["H_gauge_max_rel_error_05L_3L"] == pytest.approx(want, abs=1.5e-3)
    assert r["H_gauge_max_rel_error_05L_3L"] < 0.05   # the 10 % gauges are left out


def _stations(uw_phase_deg, shear):
    """Two stations of nine probes: a current U = 0.05 + shear z and waves whose u and w
    have amplitudes 0.06 and 0.05 m/s at every depth, w lagging u by uw_phase_deg."""
    t = np.arange(0.0, 12.0, 0.025)
    z = np.round(np.arange(0.03, 0.28, 0.03), 2)
    ids, px, pz = [], [], []
    for x in (1.2, 1.5):
        for zz in z:
            ids.append(f"s{x:.2f}_z{zz:.2f}")
            px.append(x)
            pz.append(zz)
    pz = np.array(pz)
    ph = math.radians(uw_phase_deg)
    u = (0.05 + shear * pz)[None, :] + 0.06 * np.cos(W_ * t)[:, None] + 0 * pz
    w = 0.05 * np.cos(W_ * t - ph)[:, None] + 0 * pz
    return xr.Dataset({"u": (("time", "probe"), u), "w": (("time", "probe"), w)},
                      coords={"time": t, "probe": ids, "probe_x": ("probe", px),
                              "probe_z": ("probe", pz)})


def test_shear_work_is_the_wave_stress_times_the_shear():
    from sph.analysis.along import shear_work, shear_work_share
    # a progressive wave, u and w in quadrature, gives the shear nothing
    for q in shear_work(_stations(90.0, 0.5), T, 2.0, 12.0):
        assert abs(q["Q_W_m2"]) < 1e-9
        assert np.allclose(q["U"], 0.05 + 0.5 * np.array(q["z"]), atol=1e-9)
    # 10 degrees off quadrature: <u'w'> = 0.06 * 0.05 cos(80 deg) / 2 at every depth
    rows = shear_work(_stations(80.0, 0.5), T, 2.0, 12.0)
    uw = 0.5 * 0.06 * 0.05 * math.cos(math.radians(80.0))
    want = 1000.0 * uw * 0.5 * (0.27 - 0.03)
    for q in rows:
        assert np.allclose(q["uw"], uw, rtol=1e-6)
        assert q["Q_W_m2"] == pytest.approx(want, rel=1e-6)
    # no shear, no work, whatever the stress
    assert all(abs(q["Q_W_m2"]) < 1e-9 for q in shear_work(_stations(80.0, 0.0), T, 2.0, 12.0))
    # over 0.3 m, against the flux of 2 cm waves in 0.3 m of still water
    k = theory.wavenumber(W_, D, 0.0)
    flux = 1000.0 * 9.81 * 0.02 ** 2 / 8 * theory.group_velocity_relative(k, D)
    assert shear_work_share(rows, 1.0, 2.0, 0.02, T, D) == pytest.approx(0.3 * want / flux,
                                                                         rel=1e-9)


def test_outlet_kinetic_share_is_the_bed_orbital_energy_the_outflow_carries_down():
    """rho <u'^2> / 2 at the bed of a linear wave on the current, carried down at |U| d, over
    the still wave's E c_g (c_g by differentiating the dispersion relation numerically): a
    formula with cosh for sinh, without the mean's half or at the still wave's frequency fails."""
    from sph.analysis.along import outlet_kinetic_share
    U, H0, rho, g = -0.08, 0.02, 1000.0, 9.81
    growth = theory.wave_action_ratio(W_, D, U) - 1.0
    H = H0 * (1.0 + growth)
    wave = theory.Stokes2(H * 1e-3, T, D, U)           # small: the second order is negligible
    t = np.linspace(0.0, T, 4001)[:-1]
    u, _ = wave.velocity(0.0, 0.0, t)
    ub2_mean = np.mean((u - U) ** 2) * 1e6             # back to height H
    flux_down = 0.5 * rho * ub2_mean * abs(U) * D
    k0 = theory.wavenumber(W_, D, 0.0)
    sig = lambda k: math.sqrt(g * k * math.tanh(k * D))  # noqa: E731
    cg0 = (sig(k0 * (1 + 1e-6)) - sig(k0 * (1 - 1e-6))) / (2e-6 * k0)
    expected = flux_down / (rho * g * H0 ** 2 / 8 * cg0)
    got = outlet_kinetic_share(W_, D, U, growth)
    assert got == pytest.approx(expected, rel=1e-4)
    assert 0.012 < got < 0.02                          # the opposing Umeyama current: 1.6 %
    assert outlet_kinetic_share(W_, D, -1e-9, 0.0) < 1e-9


@pytest.mark.parametrize("U", [0.08, -0.08])
def test_wave_action_less_the_outlet_only_where_the_waves_cross_an_outlet(U):
    """The opposing current's near opening is its outlet; the following current's outlet is
    past 3L, so its target is wave action's."""
    from sph.analysis.along import outlet_kinetic_share
    r = along_tank(synthetic_run(U, 0.02, growth=0.07, decay_per_L=0.02, stroke=0.02,
                                 paddle_H=0.02), T, D, U)
    if U > 0:
        assert r["outlet_kinetic_share"] == 0.0
        assert r["growth_theory_less_outlet"] == r["growth_theory"]
    else:
        f = outlet_kinetic_share(W_, D, U, r["growth_theory"])
        assert r["outlet_kinetic_share"] == pytest.approx(f, rel=1e-12)
        assert r["growth_theory_less_outlet"] == pytest.approx(
            (1 + r["growth_theory"]) * math.sqrt(1 - f) - 1, rel=1e-12)
        assert r["growth_theory"] - r["growth_theory_less_outlet"] > 0.005
