"""What drives the current's surface stall: accelerations by height band, from particle snapshots.

    python docs/validation/session10_2026-12-16/stall_forces.py lagrangian RUN T0,T1 XA,XB
    python docs/validation/session10_2026-12-16/stall_forces.py forces RUN T1,T2,... XA,XB [KEY=VALUE ...]
    python docs/validation/session10_2026-12-16/stall_forces.py decompose RUN T1,T2,... XA,XB
    python docs/validation/session10_2026-12-16/stall_forces.py phi RUN T1,T2,...
    python docs/validation/session10_2026-12-16/stall_forces.py surface RUN T0,T1

RUN is a run directory with particles.nc (snapshots of every particle) and the scene config in
its attributes. Fluid in x = XA..XB only, in 2 cm height bands.

lagrangian: Du/Dt of the same particle between consecutive snapshots, binned at the first.
forces:     the engine's own pair pass (sph.solver.Simulation.rates) recomputed on each
            snapshot: ax (pressure + artificial viscosity, no gravity). KEY=VALUE overrides a
            physics key for the recomputation (physics.alpha=0: pressure alone).
decompose:  the sum form's pressure acceleration of each fluid particle split as
            A1 = -(p_i/rho_i^2) sum_j m grad_x W_ij and A2 = -sum_j m (p_j/rho_j^2) grad_x W_ij,
            beside the difference form -sum_j m (p_j - p_i)/(rho_i rho_j) grad_x W_ij, and
            E_x = sum_j (m/rho_j) grad_x W_ij (the gradient of the volume fraction phi).
phi:        phi_i = sum_j (m/rho_j) W_ij (fluid, wall and buffer neighbours) by x bin and height
            band, and rho / rho_hydrostatic - 1, with the inlet's and outlet's fluid apart.
surface:    in 0.5 m bins over x = 2-6 m, averaged over the snapshots in T0..T1: the level
            from the highest particles (mean of the ten highest + dp/2, minus d), and the
            pressure above the local hydrostatic rho0 g (eta - z) of the top row and of the
            fluid 2.5-5 dp below the level.
"""
import json
import sys

import numpy as np
import xarray as xr

sys.path.insert(0, ".")
from sph.config import parse_override, set_dotted, validate  # noqa: E402
from sph.core.kernel import alpha_d  # noqa: E402
from sph.scene import constants, hydrostatic_density  # noqa: E402

BANDS = np.arange(0.0, 0.33, 0.02)


def _load(run):
    """The snapshots and the run's own validated scene config and constants (dp, h, mass,
    rho0, g, c0 as the engine derives them)."""
    d = xr.open_dataset(f"{run}/particles.nc")
    cfg = validate(json.loads(d.attrs["scene_config_json"]))
    return d, cfg, constants(cfg)


def _snap(d, t):
    it = int(np.argmin(np.abs(d.time.values - t)))
    return it, {k: d[k][:, it].values.astype(float) for k in ("x", "z", "u", "w", "rho", "p")}, \
        d["kind"][:, it].values


def _wendland(q, h):
    """W and dW/dr of sph.core.kernel (scalar, jitted there) for arrays of q = r/h."""
    ad = alpha_d(h)
    return ad * (1 - q / 2) ** 4 * (2 * q + 1), ad * (-5.0 * q * (1 - q / 2) ** 3) / h


def lagrangian(run, tt, xx):
    d, *_ = _load(run)
    t0, t1 = tt
    T = d.time.values
    X, Z, U, W, K = (d[k].values for k in ("x", "z", "u", "w", "kind"))
    its = [i for i in range(len(T) - 1) if t0 <= T[i] < t1]
    nb = len(BANDS) - 1
    acc, um, num = np.zeros(nb), np.zeros(nb), np.zeros(nb)
    for it in its:
        dt = T[it + 1] - T[it]
        m = (K[:, it] == 0) & (K[:, it + 1] == 0) & (X[:, it] > xx[0]) & (X[:, it] < xx[1])
        b = np.digitize(Z[:, it], BANDS) - 1
        for j in range(nb):
            s = m & (b == j)
            acc[j] += ((U[s, it + 1] - U[s, it]) / dt).sum()
            um[j] += U[s, it].sum()
            num[j] += s.sum()
    print(f"{run}: Lagrangian Du/Dt, t {t0:g}-{t1:g} s, x {xx[0]:g}-{xx[1]:g} m "
          f"({len(its)} snapshot pairs)")
    for j in range(nb - 1, -1, -1):
        if num[j]:
            print(f"  z {BANDS[j]:.2f}-{BANDS[j + 1]:.2f} m  u {100 * um[j] / num[j]:6.2f} cm/s"
                  f"  Du/Dt {1e3 * acc[j] / num[j]:+7.3f} mm/s2")


def forces(run, ts, xx, sets):
    from sph.solver import Simulation
    d, cfg, _ = _load(run)
    for text in sets:
        set_dotted(cfg, *parse_override(text))
    sim = Simulation(validate(cfg))
    if d.sizes["particle"] != sim.n:
        raise SystemExit("particles.nc and the scene disagree on the particle count")
    nb = len(BANDS) - 1
    ax, num = np.zeros(nb), np.zeros(nb)
    order = np.argsort(sim.pid)
    for t in ts:
        it, s, kind = _snap(d, t)
        for r, k in enumerate(("x", "z", "u", "w", "rho")):
            sim.S[r][order] = s[k]
        sim.S[5][order], sim.S[6][order], sim.S[7][order] = s["u"], s["w"], s["rho"]
        sim.kind[order] = kind
        sim.sort()
        sim.eos()
        sim.rates()
        x, z = sim.S[0], sim.S[1]
        m = (sim.kind == 0) & (x > xx[0]) & (x < xx[1])
        b = np.digitize(z, BANDS) - 1
        for j in range(nb):
            sel = m & (b == j)
            ax[j] += sim.ax[sel].sum()
            num[j] += sel.sum()
    print(f"{run}: engine ax (pressure + viscosity) at t = {', '.join(f'{t:g}' for t in ts)} s, "
          f"x {xx[0]:g}-{xx[1]:g} m {' '.join(sets)}")
    for j in range(nb - 1, -1, -1):
        if num[j]:
            print(f"  z {BANDS[j]:.2f}-{BANDS[j + 1]:.2f} m  ax {1e3 * ax[j] / num[j]:+8.3f} mm/s2")


def decompose(run, ts, xx):
    d, cfg, k = _load(run)
    h, m = k.h, k.mass
    nb = len(BANDS) - 1
    acc = {k: np.zeros(nb) for k in ("A1", "A2", "diff", "Ex")}
    num = np.zeros(nb)
    for t in ts:
        _, s, kind = _snap(d, t)
        X, Z, R, P = s["x"], s["z"], s["rho"], s["p"]
        near = (X > xx[0] - 2 * h) & (X < xx[1] + 2 * h)
        Xn, Zn, Rn, Pn = X[near], Z[near], R[near], P[near]
        for i in np.where((kind == 0) & (X > xx[0]) & (X < xx[1]))[0]:
            dx, dz = X[i] - Xn, Z[i] - Zn
            r = np.hypot(dx, dz)
            sel = (r < 2 * h) & (r > 0)
            _, dW = _wendland(r[sel] / h, h)
            gx = dW * dx[sel] / r[sel]
            pj, rj = Pn[sel], Rn[sel]
            j = np.digitize(Z[i], BANDS) - 1
            if 0 <= j < nb:
                acc["A1"][j] += -(P[i] / R[i] ** 2) * m * gx.sum()
                acc["A2"][j] += -(m * pj / rj ** 2 * gx).sum()
                acc["diff"][j] += -(m * (pj - P[i]) / (R[i] * rj) * gx).sum()
                acc["Ex"][j] += (m / rj * gx).sum()
                num[j] += 1
    print(f"{run}: pressure acceleration along x [mm/s2], t = {', '.join(f'{t:g}' for t in ts)} s,"
          f" x {xx[0]:g}-{xx[1]:g} m")
    print("  band            sum form   = A1 (p_i E_x)  + A2        difference form   E_x [1/m]")
    for j in range(nb - 1, -1, -1):
        if num[j]:
            a1, a2 = 1e3 * acc["A1"][j] / num[j], 1e3 * acc["A2"][j] / num[j]
            print(f"  z {BANDS[j]:.2f}-{BANDS[j + 1]:.2f} m  {a1 + a2:+8.2f}   {a1:+9.2f}     "
                  f"{a2:+9.2f}   {1e3 * acc['diff'][j] / num[j]:+9.2f}        "
                  f"{acc['Ex'][j] / num[j]:+.4f}")


def phi(run, ts):
    d, cfg, k = _load(run)
    h, m = k.h, k.mass
    cur = cfg["parts"]["current"]
    xin = cur["x_upstream"] if cur["U"] > 0 else cur["x_downstream"]
    boxes = [("fluid above the inlet, 0-2h", (xin, xin + 0.45), (0, 2 * h)),
             ("fluid 0.7-1.2 m past the inlet", (xin + 0.7, xin + 1.2), (0.05, 0.15)),
             ("fluid 2.2-3.2 m past the inlet", (xin + 2.2, xin + 3.2), (0.05, 0.15))]
    for t in ts:
        _, s, kind = _snap(d, t)
        X, Z, R = s["x"], s["z"], s["rho"]
        print(f"{run}: t = {t:g} s")
        for name, xr_, zr in boxes:
            idx = np.where((kind == 0) & (X >= xr_[0]) & (X < xr_[1]) & (Z >= zr[0]) & (Z < zr[1]))[0]
            ph = []
            for i in idx:
                r = np.hypot(X[i] - X, Z[i] - Z)
                sel = r < 2 * h
                W, _ = _wendland(r[sel] / h, h)
                ph.append((m / R[sel] * W).sum())
            rh = hydrostatic_density(Z[idx], k.depth, k)
            print(f"  {name:32s} n {len(idx):5d}  phi {np.mean(ph):.4f}  "
                  f"rho/rho_h - 1 {1e3 * np.mean(R[idx] / rh - 1):+6.2f}e-3")


def surface(run, tt):
    d, cfg, k = _load(run)
    dp, depth, rg = k.dp, k.depth, k.rho0 * k.g
    xe = np.arange(2.0, 6.01, 0.5)
    T = d.time.values
    its = [i for i in range(len(T)) if tt[0] <= T[i] <= tt[1]]
    eta, top, below = (np.zeros(len(xe) - 1) for _ in range(3))
    for it in its:
        _, s, kind = _snap(d, T[it])
        X, Z, P = s["x"], s["z"], s["p"]
        for b, a in enumerate(xe[:-1]):
            m = (kind == 0) & (X >= a) & (X < a + 0.5)
            e = np.sort(Z[m])[-10:].mean() + dp / 2
            s1 = m & (Z > e - 1.5 * dp)
            s3 = m & (Z <= e - 2.5 * dp) & (Z > e - 5 * dp)
            eta[b] += (e - depth) / len(its)
            top[b] += (P[s1] - rg * (e - Z[s1])).mean() / len(its)
            below[b] += (P[s3] - rg * (e - Z[s3])).mean() / len(its)
    print(f"{run}: {tt[0]:g}-{tt[1]:g} s ({len(its)} snapshots); x bins from",
          " ".join(f"{v:6.2f}" for v in xe[:-1]))
    print("  level - d [mm]              ", " ".join(f"{1e3 * v:6.2f}" for v in eta))
    print("  top row, p excess [Pa]      ", " ".join(f"{v:6.1f}" for v in top))
    print("  2.5-5 dp down, p excess [Pa]", " ".join(f"{v:6.1f}" for v in below))


if __name__ == "__main__":
    cmd, run = sys.argv[1], sys.argv[2]
    nums = lambda a: [float(v) for v in a.split(",")]  # noqa: E731
    if cmd == "lagrangian":
        lagrangian(run, nums(sys.argv[3]), nums(sys.argv[4]))
    elif cmd == "forces":
        forces(run, nums(sys.argv[3]), nums(sys.argv[4]), sys.argv[5:])
    elif cmd == "decompose":
        decompose(run, nums(sys.argv[3]), nums(sys.argv[4]))
    elif cmd == "phi":
        phi(run, nums(sys.argv[3]))
    elif cmd == "surface":
        surface(run, nums(sys.argv[3]))
    else:
        raise SystemExit(__doc__)
