"""The cuda backend's compile table and performance model, written into docs/notes/gpu.md
between its generated markers (``python workflow/scripts/gpu_table.py docs/notes/gpu.md``).

Table: every kernel the backend launches, compiled by numba-cuda for sm_80 and sm_90 and
assembled by ptxas -v: registers, spills, stack, the occupancy the registers allow at the
backend's block size (sph/gpu/check.py).

Model: the pair pass's work per pair counted, not estimated: the one source's gather body
(``fluid_rates_at``) is run in plain Python on a still-water tank with every float a
counting float, so each add, multiply, division and square root it does is counted, and
every read of a neighbour's array element; divided by the candidate pairs and the pairs
within 2h. With the H100's published peaks these give the particle-steps/s the pair pass
allows at 10^6 particles, the bound the device script's measurement is held against.
"""
from __future__ import annotations

import json
import math
import sys
import types
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

BEGIN = "<!-- generated:gpu-table begin (workflow/scripts/gpu_table.py; do not edit) -->"
END = "<!-- generated:gpu-table end -->"
MBEGIN = "<!-- generated:gpu-model begin (workflow/scripts/gpu_table.py; do not edit) -->"
MEND = "<!-- generated:gpu-model end -->"

# NVIDIA H100 SXM5 (80 GB) datasheet peaks, without tensor cores, and its SM count
H100 = {"fp64_flops": 33.5e12, "fp32_flops": 66.9e12, "dram_bytes": 3.35e12, "sms": 132,
        "clock_hz": 1.755e9}
# the flop cost the model gives a division and a square root (each a software sequence of
# about this many FMA-pipe operations in PTX for float64, a few for float32's approximations)
DIV_SQRT_COST = {"float64": 20, "float32": 4}


def table(rows) -> str:
    lines = ["| kernel | precision | target | registers | spill stores / loads (bytes) | "
             "stack (bytes) | occupancy at 256 threads a block |",
             "|---|---|---|---:|---:|---:|---:|"]
    best = {}
    for r in rows:   # one row per kernel, precision and target (the largest over signatures)
        key = (r["kernel"], r["precision"], r["target"])
        if key not in best or r["registers"] > best[key]["registers"]:
            best[key] = r
    for key in sorted(best):
        r = best[key]
        lines.append(f"| `{r['kernel']}` | {r['precision']} | {r['target']} | "
                     f"{r['registers']} | {r['spill_stores']} / {r['spill_loads']} | "
                     f"{r['stack']} | {100 * r['occupancy']:.1f} % |")
    return "\n".join(lines)


class _Count:
    def __init__(self):
        self.n = dict.fromkeys(("add", "mul", "div", "sqrt"), 0)
        self.reads = 0


C = _Count()


class Fl(float):
    """A float that counts the arithmetic done with it."""

    def _op(kind, f):
        def g(a, b):
            C.n[kind] += 1
            return Fl(f(float(a), float(b)))
        return g

    __add__ = _op("add", lambda a, b: a + b)
    __radd__ = _op("add", lambda a, b: b + a)
    __sub__ = _op("add", lambda a, b: a - b)
    __rsub__ = _op("add", lambda a, b: b - a)
    __mul__ = _op("mul", lambda a, b: a * b)
    __rmul__ = _op("mul", lambda a, b: b * a)
    __truediv__ = _op("div", lambda a, b: a / b)
    __rtruediv__ = _op("div", lambda a, b: b / a)

    def __neg__(self):
        return Fl(-float(self))


class Arr:
    """An array whose element reads are counted."""

    def __init__(self, a, wrap=True):
        self.a = [Fl(v) for v in a] if wrap else list(a)
        self.shape = (len(self.a),)

    def __getitem__(self, i):
        C.reads += 1
        return self.a[i]

    def __setitem__(self, i, v):
        self.a[i] = v


def pair_counts(dp=0.01, h_over_dp=2.5, length=0.4, depth=0.2):
    """Operations and neighbour reads a fluid particle's gather body does, per candidate
    and per neighbour within 2h, on the interior of a still-water tank."""
    from sph.config import validate
    from sph.core.build import family, physics_functions
    from sph.solver import Simulation
    sim = Simulation(validate({"name": "count", "resolution": {"dp": dp},
                               "physics": {"h_over_dp": h_over_dp},
                               "tank": {"length": length, "height": depth},
                               "fluid": {"depth": depth}, "run": {"t_end": 1.0}}))
    sim.sort()
    sim.advance()
    k, g = sim.k, sim.grid
    mathc = types.SimpleNamespace(sqrt=lambda v: (C.n.__setitem__("sqrt", C.n["sqrt"] + 1),
                                                  Fl(math.sqrt(v)))[1], floor=math.floor)
    fam = family([(fn, lambda f: f) for fn in physics_functions()], "count", "float64",
                 extra={"F": Fl, "math": mathc, "CORRECTED": False,
                        "PERIODIC": False, "SHIFTED": False})
    x, z = sim.S[0], sim.S[1]
    # interior fluid: full kernel support, no wall or surface within 2h
    pick = np.where((sim.kind == 0) & (x > 3 * k.h) & (x < length - 3 * k.h)
                    & (z > 3 * k.h) & (z < depth - 3 * k.h))[0][:40]
    arrs = {name: Arr(v) for name, v in (("x", x), ("z", z), ("u", sim.S[2]), ("w", sim.S[3]),
                                          ("rho", sim.S[4]), ("pr", sim.pr), ("cs", sim.cs),
                                          ("irho", sim.irho), ("hq", sim.hq))}
    kind = Arr(sim.kind, wrap=False)
    zero = [np.zeros(sim.n) for _ in range(6)]
    cand = near = 0
    C.n = dict.fromkeys(C.n, 0)
    C.reads = 0
    for i in pick:
        xa, xb, za, zb = fam.cell_window(int(sim.cell[i]), g.nx, g.nz, g.period)
        for rx in range(xa, xb + 1):
            j0, j1 = g.cell_start[rx * g.nz + za], g.cell_start[rx * g.nz + zb]
            d2 = (x[j0:j1] - x[i]) ** 2 + (z[j0:j1] - z[i]) ** 2
            cand += j1 - j0
            near += int(np.sum(d2 < 4 * k.h * k.h))
        fam.fluid_rates_at(int(i), arrs["x"], arrs["z"], arrs["u"], arrs["w"], arrs["rho"],
                           arrs["pr"], arrs["cs"], arrs["irho"], arrs["hq"], kind, sim.cell,
                           g.cell_start, g.nx, g.nz, g.period, Fl(k.h), Fl(k.mass), Fl(k.alpha),
                           Fl(sim.alpha_wall), Fl(k.eps), Fl(sim.alpha_d), Fl(sim.delta),
                           Fl(k.c0), None, None, np.zeros((1, 5)), 0, 0.0,
                           *zero, np.zeros((1, 9)))
    return {"particles_counted": len(pick), "candidates_per_particle": cand / len(pick),
            "neighbours_per_particle": near / len(pick),
            "ops_per_particle": {kk: v / len(pick) for kk, v in C.n.items()},
            "reads_per_particle": C.reads / len(pick), "h_over_dp": h_over_dp}


LAUNCH_S = 5e-6   # a kernel launch's cost on the host, and a step's one copy back


def model(counts, rows, launches) -> dict:
    """The particle-steps/s that 10^6 particles allow at the H100's peaks, stage by stage in
    sequence: the pair pass's counted flops at the float peak (a division or a square root
    at DIV_SQRT_COST), one pass of memory over every per-particle array each other kernel
    of the step takes, and the launches. Neighbour reads are left to the caches: at 8 bytes
    each from memory they would bound the pair pass alone at the figure given."""
    ops = counts["ops_per_particle"]
    occ = {r["precision"]: r["occupancy"] for r in rows
           if r["kernel"] == "k_rates" and r["target"] == "sm_90"}
    stream = sum(b for name, b in launches if name != "k_rates")
    own = sum(b for name, b in launches if name == "k_rates")
    n = 1e6
    out = {}
    for prec, peak in (("float64", H100["fp64_flops"]), ("mixed", H100["fp32_flops"])):
        cost = DIV_SQRT_COST["float64" if prec == "float64" else "float32"]
        flops = ops["add"] + ops["mul"] + cost * (ops["div"] + ops["sqrt"])
        t_pair = flops / peak
        t_stream = (stream + own) / H100["dram_bytes"]
        t_launch = (len(launches) + 1) * LAUNCH_S / n
        out[prec] = {"flops_per_particle": flops, "occupancy_k_rates_sm90": occ.get(prec),
                     "stream_bytes_per_particle": stream + own,
                     "launches_per_step": len(launches),
                     "s_per_particle_step": {"pair_flops": t_pair, "memory": t_stream,
                                             "launches": t_launch},
                     "neighbour_reads_from_memory_bound":
                         1.0 / (counts["reads_per_particle"] * 8 / H100["dram_bytes"]),
                     "predicted_particle_steps_s": 1.0 / (t_pair + t_stream + t_launch)}
    return out


def model_text(counts, m) -> str:
    ops = counts["ops_per_particle"]
    r0 = m["float64"]
    lines = [
        f"Counted on {counts['particles_counted']} interior fluid particles of a still-water "
        f"tank at h/dp = {counts['h_over_dp']:g} (the gather body run with counting floats): "
        f"{counts['candidates_per_particle']:.1f} candidates and "
        f"{counts['neighbours_per_particle']:.1f} neighbours within 2h a particle; a "
        f"particle's pair sums cost {ops['add']:.0f} adds, {ops['mul']:.0f} multiplies, "
        f"{ops['div']:.0f} divisions and {ops['sqrt']:.0f} square roots, and "
        f"{counts['reads_per_particle']:.0f} neighbour reads "
        f"({counts['reads_per_particle'] * 8 / 1e3:.1f} kB at 8 bytes; from memory alone they "
        f"would bound the pass at {r0['neighbour_reads_from_memory_bound']:.3g} "
        f"particle-steps/s). A step of `wave_alone` launches {r0['launches_per_step']} "
        f"kernels whose per-particle arrays hold {r0['stream_bytes_per_particle']} bytes a "
        f"particle.",
        "",
        f"| precision | flops a particle (div, sqrt at {DIV_SQRT_COST['float64']} / "
        f"{DIV_SQRT_COST['float32']}) | k_rates occupancy, sm_90 | ns a particle-step: pair "
        f"flops / memory / launches | predicted at 10^6 particles, H100 |",
        "|---|---:|---:|---:|---:|"]
    for prec, r in m.items():
        t = r["s_per_particle_step"]
        lines.append(f"| {prec} | {r['flops_per_particle']:.0f} | "
                     f"{100 * r['occupancy_k_rates_sm90']:.1f} % | "
                     f"{1e9 * t['pair_flops']:.3f} / {1e9 * t['memory']:.3f} / "
                     f"{1e9 * t['launches']:.3f} | "
                     f"**{r['predicted_particle_steps_s']:.3g}** particle-steps/s |")
    return "\n".join(lines)


def _replace(text, begin, end, body):
    a, b = text.index(begin), text.index(end)
    return text[:a + len(begin)] + "\n" + body + "\n" + text[b:]


def main(argv):
    from sph.gpu.check import compile_table, step_launches
    note = Path(argv[1])
    rows = compile_table(root=str(ROOT))
    counts = pair_counts()
    m = model(counts, rows, step_launches(root=str(ROOT)))
    text = note.read_text()
    text = _replace(text, BEGIN, END, table(rows))
    text = _replace(text, MBEGIN, MEND, model_text(counts, m))
    note.write_text(text)
    if len(argv) > 2:
        Path(argv[2]).write_text(json.dumps({"rows": rows, "counts": counts, "model": m},
                                            indent=2, default=str))
    print(f"wrote {note}")


if __name__ == "__main__":
    main(sys.argv)
