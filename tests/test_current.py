"""Current generator: layout, refusals, and a coarse current-alone run.

The run (dp = 0.02 m, 4 s) must carry the flux it is asked for: the recycled volume matches
U d t, the particle count is exact, and the depth-mean velocity at x = 3L has the sign and the
size of U. A generator with the wrong sign, a broken map (particles lost or duplicated), or
buffers that do not move would each fail one of these.
"""
import json

import numpy as np
import pytest
from sph.analysis import open_dataset
from scipy.spatial import cKDTree

from sph.cli import main
from sph.config import ConfigError, load_scene
from sph.core import kinds
from sph.solver import Simulation

SCENE = "config/scenes/current_alone.yaml"
# the seconds-long runs here take the slides' 0.82 s start under the lid (the scene's own
# seiche ramp lasts 11.3 s)
SLIDES_START = ["--set", "parts.current.ramp=slides", "--set", "parts.current.rigid_lid=true"]


def build(**kw):
    kw.setdefault("resolution.dp", 0.02)
    return Simulation(load_scene(SCENE, **kw))


@pytest.mark.parametrize("U", [0.08, -0.08])
def test_layout_follows_the_sign_of_U(U):
    sim = build(**{"parts.current.U": U})
    cur = next(p for p in sim.parts if p.name == "current")
    xi = sim.x[sim.kind == kinds.BUFFER_IN]
    xo = sim.x[sim.kind == kinds.BUFFER_OUT]
    # both buffers hold n_b rows of n_col particles
    assert len(xi) == len(xo) == cur.c["n_b"] * cur.n_col
    if U > 0:
        assert xi.mean() < 2.0 < xo.mean()
    else:
        assert xo.mean() < 2.0 < xi.mean()
    # the flux-corrected channel velocity carries U d through n_col columns
    assert cur.n_col * 0.02 * cur.Uc * np.sin(cur.theta) == pytest.approx(abs(U) * 0.30)
    # the recycling map takes the outlet channel's bottom (depth n_b dp) onto the inlet's
    a = cur.c["n_b"] * 0.02
    zb = sim.z[sim.kind == kinds.BUFFER_OUT].min()
    row_o = np.sort(xo[np.isclose(sim.z[sim.kind == kinds.BUFFER_OUT], zb)])
    row_i = np.sort(xi[np.isclose(sim.z[sim.kind == kinds.BUFFER_IN], zb)])
    assert (cur.x_out + cur.lam_out * a) - cur.shift == pytest.approx(cur.x_in + cur.lam_in * a)
    # ... and the bottom rows, half a spacing above, line up after the map (the channels
    # lean in opposite directions, so the rows are one spacing apart in x there)
    assert np.allclose(row_o - cur.shift + 2 * cur.lam_out * 0.01, row_i)
    # no wall particle left inside a channel; none overlaps another particle (the scene's
    # hydrostatic lattice puts the fluid rows up to 1 % closer than dp near the bed)
    dmin, _ = cKDTree(np.c_[sim.x, sim.z]).query(np.c_[sim.x, sim.z], k=2)
    assert dmin[:, 1].min() > 0.95 * 0.02


@pytest.mark.parametrize("key,value,words", [
    ("parts.current.x_downstream", 7.4, "overlaps the sponge"),
    ("parts.current.x_upstream", 0.1, "paddle travel"),
    ("parts.current.x_downstream", 1.0, "overlaps the upstream opening"),
    ("parts.current.D", 0.02, "needs >= 2 columns"),
    ("parts.current.n_b", 2, "kernel support"),
])
def test_bad_layouts_are_refused_by_key(key, value, words):
    with pytest.raises(ConfigError) as e:
        build(**{key: value})
    assert key.split(".")[-1] in str(e.value) and words in str(e.value)


def test_channel_past_the_right_wall_is_refused():
    with pytest.raises(ConfigError, match="x_downstream must be <="):
        build(**{"parts.current.x_downstream": 9.3, "parts.sponge.x_start": 9.6,
                 "parts.sponge.length": 0.1})


def test_blocking_current_is_refused_before_the_run():
    with pytest.raises(ConfigError) as e:
        Simulation(load_scene("config/scenes/wave_opposing_current.yaml",
                              **{"resolution.dp": 0.02, "parts.current.U": -0.6}))
    msg = str(e.value)
    assert "parts.current.U" in msg and "block" in msg


@pytest.fixture(scope="module")
def current_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("current_alone")
    rc = main(["run", SCENE, "--out", str(out), "--dp", "0.02", "--t-end", "4",
               "--threads", "2", *SLIDES_START])
    assert rc == 0
    return open_dataset(out / "probes.nc"), json.loads((out / "summary.json").read_text())


def test_particle_count_is_exact(current_run):
    ds, s = current_run
    start, end = s["particles_start"], s["particles_end"]
    assert sum(start.values()) == sum(end.values())
    moving = ds["current_n_fluid"] + ds["current_n_inlet"] + ds["current_n_outlet"]
    assert float(moving.max()) == float(moving.min())
    assert float(ds["n_outside"].max()) == 0


def test_recycled_volume_matches_the_flux(current_run):
    ds, _ = current_run
    t = ds["time"].values
    t0 = ds.attrs["current_t0"]
    # volume per unit width through the outlet bottom: U d (t - t0/2) after the ramp,
    # delayed by the outlet buffer's transit time
    vol = ds["current_recycled"].values * 0.02 ** 2
    rel = vol[-1] / (0.08 * 0.30 * (t[-1] - 0.5 * t0))
    assert 0.6 < rel < 1.1, rel
    # net release into the tank (a released particle pushed back into the inlet buffer rises
    # again and is counted twice by current_released: gross 1.08 of the flux with u alone in
    # the continuity, 1.13 with the XSPH drift, absorbed 1.007 in both)
    net = (ds["current_released"].values - ds["current_returned"].values) * 0.02 ** 2
    assert net[-1] / (0.08 * 0.30 * (t[-1] - 0.5 * t0)) == pytest.approx(1.0, abs=0.1)


def test_depth_mean_velocity_at_3L(current_run):
    ds, _ = current_run
    late = ds.sel(time=slice(2.5, None))
    ids = [str(p) for p in ds["probe"].values if str(p).startswith("u_z")]
    u = late["u"].sel(probe=ids).mean("time").values
    assert np.all(np.isfinite(u))
    assert u.mean() == pytest.approx(0.08, rel=0.15), u
    w = late["w"].sel(probe=ids).mean("time").values
    assert np.max(np.abs(w)) < 0.2 * 0.08, w


def test_opposing_layout_drives_the_current_upstream(tmp_path):
    out = tmp_path / "opposing"
    rc = main(["run", SCENE, "--out", str(out), "--dp", "0.02", "--t-end", "3",
               "--threads", "2", "--set", "parts.current.U=-0.08", *SLIDES_START])
    assert rc == 0
    ds = open_dataset(out / "probes.nc")
    late = ds.sel(time=slice(2.0, None))
    ids = [str(p) for p in ds["probe"].values if str(p).startswith("u_z")]
    assert late["u"].sel(probe=ids).mean().item() == pytest.approx(-0.08, rel=0.2)
    moving = ds["current_n_fluid"] + ds["current_n_inlet"] + ds["current_n_outlet"]
    assert float(moving.max()) == float(moving.min())
    assert ds["current_recycled"].values[-1] > 0


def _current(sim):
    return next(p for p in sim.parts if type(p).__name__ == "Current")


def test_ramp_is_linear_to_t0_and_t0_is_what_the_key_says():
    k_slides = _current(build(**{"parts.current.ramp": "slides"}))
    # the slides' t0 = (|U| / D) (c0 / g)^2 with c0 = 10 sqrt(g d) (0.82 s at the Umeyama conditions)
    assert k_slides.t0 == pytest.approx(0.08 / 0.3 * (10 * np.sqrt(9.81 * 0.3) / 9.81) ** 2,
                                        rel=1e-9)
    k_seiche = _current(build(**{"parts.current.ramp": "seiche"}))
    assert k_seiche.t0 == pytest.approx(2 * 9.7 / np.sqrt(9.81 * 0.3), rel=1e-9)  # 11.31 s
    k_fixed = _current(build(**{"parts.current.ramp": "seiche", "parts.current.ramp_time": 3.0}))
    assert k_fixed.t0 == 3.0
    for part in (k_slides, k_seiche, k_fixed):
        t0 = part.t0
        for f in (0.1, 0.5, 0.9):
            zeta, ux, wz = part.velocities(f * t0)
            assert zeta == pytest.approx(f)
            assert np.hypot(ux, wz) == pytest.approx(f * part.Uc)
        for t in (t0, 1.5 * t0, 10 * t0):
            assert part.velocities(t)[0] == 1.0


@pytest.mark.parametrize("lid", [True, False])
def test_rigid_lid_holds_the_top_rows_during_the_ramp_only(lid):
    sim = build(**{"resolution.dp": 0.04, "parts.current.ramp_time": 0.05,
                   "parts.current.rigid_lid": lid})
    cur = _current(sim)
    z_lid = 0.30 - cur.c["lid_layers"] * 0.04
    held, after = [], []
    while sim.t < 0.3:
        sim.sort()
        euler = sim.advance()
        t_before = sim.t
        sim.integrate(euler)
        top = (sim.kind == kinds.FLUID) & (sim.z > z_lid)
        w_top = float(np.max(np.abs(sim.w[top])))
        (held if t_before + sim.dt <= cur.t0 else after).append(w_top)
    assert held and after
    if lid:
        assert max(held) == 0.0          # held exactly while t <= t0
    else:
        assert max(held) > 0.0
    assert max(after) > 0.0              # and let go after it



def _seiche_mm(ds, a, b, gauge="g_0.5m"):
    """Standard deviation over [a, b] of the 1 s running mean of eta at the paddle end
    (the first sloshing mode's antinode) [mm]."""
    t = ds["time"].values
    y = ds["eta"].sel(gauge=gauge).values
    k = int(round(1.0 / (t[1] - t[0])))
    ym = np.convolve(y, np.ones(k) / k, mode="same")
    m = (t >= a) & (t <= b)
    return 1e3 * float(np.std(ym[m]))


@pytest.fixture(scope="module")
def lidless_starts(tmp_path_factory):
    out = {}
    for ramp in ("slides", "seiche"):
        d = tmp_path_factory.mktemp(f"lidless_{ramp}")
        rc = main(["run", SCENE, "--out", str(d), "--dp", "0.04", "--t-end", "24",
                   "--threads", "2", "--checkpoint-every", "0",
                   "--set", "parts.current.rigid_lid=false",
                   "--set", f"parts.current.ramp={ramp}"])
        assert rc == 0
        out[ramp] = open_dataset(d / "probes.nc")
    return out


def test_seiche_ramp_leaves_less_sloshing_than_the_slides_ramp(lidless_starts):
    """Without the lid the slides' 0.82 s ramp is an impulsive start for the 11 s sloshing
    mode; a linear ramp one sloshing period long leaves it (nearly) at rest."""
    slides, seiche = lidless_starts["slides"], lidless_starts["seiche"]
    assert seiche.attrs["current_t0"] == pytest.approx(11.31, abs=0.01)
    a, b = 12.0, 24.0
    s_slides, s_seiche = _seiche_mm(slides, a, b), _seiche_mm(seiche, a, b)
    assert s_seiche < 0.5 * s_slides, (s_seiche, s_slides)
    # and the current it leaves is the one asked for
    late = seiche.sel(time=slice(16.0, 24.0))
    ids = [str(p) for p in seiche["probe"].values if str(p).startswith("u_z")]
    assert late["u"].sel(probe=ids).mean().item() == pytest.approx(0.08, rel=0.1)


@pytest.mark.parametrize("mode", ["fluid", "wave"])
def test_buffer_pressure_follows_the_fluid_above_its_opening(mode):
    """buffer_pressure: the buffers and the walls beside an opening take the hydrostatic
    density plus the fluid's departure from it just above that opening, and only that
    opening's; the wave mode passes a sudden departure and takes a lasting one out."""
    sim = build(**{"parts.current.buffer_pressure": mode})
    cur = next(p for p in sim.parts if p.name == "current")
    k, S, kind = cur.k, sim.S, sim.kind
    x, z, rho = S[0], S[1], S[4]

    def rho_h(zz):
        return k.rho0 * (1.0 + k.rho0 * k.g * (k.depth - zz) / k.B) ** (1.0 / 7.0)

    lo, nbin = cur._pbins[1]  # the outlet's bins
    above = (kind == kinds.FLUID) & (z > 0) & (z < 2 * k.h) & (x >= lo) & \
        (x < lo + nbin * cur._pw)
    assert above.sum() > 20
    delta = 0.37
    rho[above] = rho_h(z[above]) + delta
    dt = 0.1 * cur.c["buffer_pressure_tau"]
    cur._buffer_pressure(sim, dt)
    out = kind == kinds.BUFFER_OUT
    inl = kind == kinds.BUFFER_IN
    got_out = rho[out] - rho_h(z[out])
    expect = delta if mode == "fluid" else delta * (1 - 0.1)
    assert np.allclose(got_out, expect, atol=1e-9)
    # the inlet's fluid was left hydrostatic: its buffer gains nothing
    assert np.abs(rho[inl] - rho_h(z[inl])).max() < 0.02 * delta
    walls = kind == kinds.WALL_IMPOSED
    near_out = walls & (x >= lo) & (x < lo + nbin * cur._pw)
    assert near_out.sum() > 0 and (walls & ~near_out).sum() > 0
    assert np.allclose(rho[near_out] - rho_h(z[near_out]), expect, atol=1e-9)
    assert np.abs(rho[walls & ~near_out] - rho_h(z[walls & ~near_out])).max() < 0.02 * delta
    # a departure that lasts: kept in full by fluid, taken out by wave within 5 tau
    for _ in range(50):
        rho[above] = rho_h(z[above]) + delta
        cur._buffer_pressure(sim, dt)
    left = np.abs(rho[out] - rho_h(z[out])).max()
    if mode == "fluid":
        assert left == pytest.approx(delta, abs=1e-9)
    else:
        assert left < 0.01 * delta


def test_hooks_visit_exactly_the_buffers_and_the_fluid_under_the_bed():
    """The current's hooks touch only what current_collect lists: every buffer particle
    and every fluid particle below z = 0, nothing else. A predicate that missed a kind would
    leave buffers unmoved or fluid unrecycled; one that took more would only cost time."""
    from sph.core.cpu import F64
    rng = np.random.default_rng(3)
    n = 5000
    kind = rng.choice([kinds.FLUID, kinds.WALL, kinds.PADDLE, kinds.BUFFER_IN,
                       kinds.BUFFER_OUT, kinds.WALL_IMPOSED], n).astype(np.int32)
    z = rng.uniform(-0.2, 0.3, n)
    idx = np.full(n, -1, np.int64)
    m = F64.current_collect(kind, z, idx)
    want = np.nonzero((kind == kinds.BUFFER_IN) | (kind == kinds.BUFFER_OUT)
                      | ((kind == kinds.FLUID) & (z < 0.0)))[0]
    assert m == want.size
    assert np.array_equal(idx[:m], want)


def test_parts_run_in_the_declared_order_whatever_was_imported_first(monkeypatch):
    """The solver calls the parts' hooks in sph.parts.ORDER, not in the order their modules
    happened to register: the same scene gives the same run from the CLI and from a test."""
    import sph.parts as parts
    cfg = load_scene("config/scenes/wave_opposing_current.yaml", **{"resolution.dp": 0.02})
    reversed_registry = dict(reversed(list(parts.REGISTRY.items())))
    monkeypatch.setattr(parts, "REGISTRY", reversed_registry)
    from sph.scene import constants
    names = [p.name for p in parts.build_parts(cfg, constants(cfg))]
    assert names == ["current", "piston", "sponge"]
