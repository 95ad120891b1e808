"""Mixed precision against float64 on one wave scene: every wave metric of the validation
tier for two runs of it, written into docs/notes/gpu.md between its markers.

    python workflow/scripts/precision_table.py FLOAT64_RUN MIXED_RUN docs/notes/gpu.md

Each RUN is a run folder (probes.nc, summary.json) of the same scene at the same dp, the
first with physics.precision = float64 (the tier's run), the second with mixed; the metrics
are the tier's wave analysis (sph.analysis.waves and .along), as analyse_wave.py takes them.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

BEGIN = "<!-- generated:precision begin (workflow/scripts/precision_table.py; do not edit) -->"
END = "<!-- generated:precision end -->"
# the tier's criteria for a wave scene (config/criteria.yaml), then the factors of H at 3L
CRITERIA = [("H_rel_error", "H at 3L"), ("L_rel_error", "L"), ("Kr", "K_r"),
            ("u_crest_nrmse", "u crest"), ("u_trough_nrmse", "u trough"),
            ("u_mean_nrmse", "u mean")]
FACTORS = [("stroke_rel_to_law", "stroke / law"),
           ("H_still_rel_error", "H_still / linear for the stroke"),
           ("decay_per_wavelength", "decay per L")]
METRICS = CRITERIA + FACTORS


def metrics(run: Path) -> dict:
    from sph.analysis import open_dataset
    from sph.analysis.along import along_tank
    from sph.analysis.waves import scene_current, target_height, wave_metrics
    ds = open_dataset(run / "probes.nc")
    cfg = json.loads(ds.attrs["scene_config_json"])
    pc = cfg["parts"]["piston"]
    U = scene_current(cfg, None)
    H = target_height(cfg, U)
    m = wave_metrics(ds, H, pc["T"], cfg["fluid"]["depth"], U)
    m.update({k: v for k, v in along_tank(ds, pc["T"], cfg["fluid"]["depth"], U, H).items()
              if not isinstance(v, (list, dict))})
    s = json.loads((run / "summary.json").read_text())
    m.update({"precision": cfg["physics"].get("precision", "float64"), "scene": cfg["name"],
              "dp": cfg["resolution"]["dp"], "engine": s.get("sph_source_hash"),
              "wall_s": s["wall_seconds"], "steps": s["steps"]})
    return m


def table(a: dict, b: dict) -> str:
    lines = [f"`{a['scene']}` at dp = {a['dp']:g} m, {a['steps']} and {b['steps']} steps, "
             f"engine `{a['engine']}` and `{b['engine']}` (CPU backend):", "",
             "| metric | float64 | mixed | mixed − float64 [points] |", "|---|---:|---:|---:|"]
    worst = {"criteria": 0.0, "factors": 0.0}
    for group, rows in (("criteria", CRITERIA), ("factors", FACTORS)):
        for key, name in rows:
            va, vb = float(a[key]), float(b[key])
            worst[group] = max(worst[group], abs(vb - va) * 100)
            lines.append(f"| {name}{'' if group == 'criteria' else ' (factor)'} | "
                         f"{100 * va:.3f} % | {100 * vb:.3f} % | {100 * (vb - va):+.3f} |")
    lines += ["", f"Largest difference: {worst['criteria']:.3f} points over the tier's "
              f"criteria, {worst['factors']:.3f} over the factors of H at 3L. Wall time "
              f"{a['wall_s']:.0f} s and {b['wall_s']:.0f} s on 2 threads (a machine shared with "
              f"other work: not a benchmark)."]
    return "\n".join(lines)


def main(argv):
    a, b, note = metrics(Path(argv[1])), metrics(Path(argv[2])), Path(argv[3])
    if a["precision"] != "float64" or b["precision"] != "mixed":
        raise SystemExit(f"expected a float64 then a mixed run, got {a['precision']} and "
                         f"{b['precision']}")
    text = note.read_text()
    i, j = text.index(BEGIN), text.index(END)
    note.write_text(text[:i + len(BEGIN)] + "\n" + table(a, b) + "\n" + text[j:])
    print(f"wrote {note}")


if __name__ == "__main__":
    main(sys.argv)
