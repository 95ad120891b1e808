"""Publish a workflow's results into docs/ and write the README's tables from them.

    python workflow/scripts/publish.py copy RESULTS DEST --config CONFIG   tables, figures, MANIFEST.json
    python workflow/scripts/publish.py readme                              README.md and docs/validation/README.md
    python workflow/scripts/publish.py check                               exit 1 if either differs from what readme writes

``copy`` takes the tables and figures a workflow made under RESULTS (``results/validation``
for the validation tier) and writes them under DEST (``docs/validation/tier``), with a
``MANIFEST.json`` naming the engine every run was made with. ``readme`` reads only what was
published (``docs/validation/``) and rewrites the blocks of README.md between the markers
``<!-- generated:NAME begin ... -->`` and ``<!-- generated:NAME end -->``, and the whole of
``docs/validation/README.md``. Nothing in those blocks is typed by hand: change a published
table, run ``readme``, and the README changes. The Snakemake rules ``publish`` and
``readme`` run these (docs/workflow.md).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import platform
import re
import shutil
import sys
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

import pandas as pd
import yaml
from sph.analysis.convergence import pareto_front
from sph.config import load_scene

ROOT = Path(__file__).resolve().parents[2]
TIER = ROOT / "docs" / "validation" / "tier"
FULL = ROOT / "docs" / "validation" / "full"
CONVERGENCE = ROOT / "docs" / "validation" / "convergence"
STUDIES = ROOT / "docs" / "validation" / "studies"
CFL = ROOT / "docs" / "validation" / "cfl"
STANDING = ROOT / "docs" / "validation" / "standing"
FRONT = ROOT / "docs" / "validation" / "front"
# the configs whose union is config/config.yaml, each rerun in one sitting and published on
# its own (tests/test_publications.py keeps the union equal to the full config)
PUBLICATIONS = [("validation.yaml", TIER), ("convergence.yaml", CONVERGENCE),
                ("studies.yaml", STUDIES), ("cfl.yaml", CFL), ("standing.yaml", STANDING),
                ("front.yaml", FRONT)]
CRITERIA = ROOT / "config" / "criteria.yaml"
VALIDATION_PAGE = ROOT / "docs" / "validation" / "README.md"
README = ROOT / "README.md"

# the scenes of the summary, in the order a reader meets them, and the table of their
# checks; a scene's first criterion in config/criteria.yaml is its headline
SCENES = [
    ("still_water", "still_water"),
    ("dam_break", "dam_break"),
    ("wave_alone", "waves"),
    ("current_alone", "currents"),
    ("wave_following_current", "waves"),
    ("wave_opposing_current", "waves"),
]
PACKAGES = ["numpy", "numba", "pandas", "xarray", "netCDF4", "matplotlib", "raschii", "scipy",
            "snakemake"]


# ---------------------------------------------------------------- copy (publish)

def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


def _relative(path) -> str:
    """The path as the repository names it (relative to its root) where it lies inside."""
    p = Path(path).resolve()
    try:
        return p.relative_to(ROOT).as_posix()
    except ValueError:
        return str(path)


# the physics keys that name a wave run's scheme (the speed-against-error figure's marker)
SCHEME_KEYS = ("shifting", "shifting_every", "gradient_correction", "correction_lag",
               "correction_form", "alpha", "hydrostatic_split", "wall_boundary")
# the wave scenes' scheme before they took shifting and the lagged correction: the scheme of
# a publication whose manifest does not record its runs' schemes (all of those predate it),
# with the run's overrides on top
PLAIN_WAVE_SCHEME = {"shifting": 0.0, "shifting_every": 1, "gradient_correction": 0.0,
                     "correction_lag": False, "correction_form": "reverse", "alpha": 0.001,
                     "hydrostatic_split": False, "wall_boundary": "dynamic"}


def _run_scheme(run_dir: Path):
    """The scheme keys a run ran with, from its probes.nc (the resolved scene it records);
    None without one."""
    f = Path(run_dir) / "probes.nc"
    if not f.is_file():
        return None
    import netCDF4
    with netCDF4.Dataset(f) as ds:
        cfg = json.loads(ds.getncattr("scene_config_json"))
    return {k: cfg["physics"][k] for k in SCHEME_KEYS if k in cfg["physics"]}


def scheme_label(ph: dict) -> str:
    """A scheme in words: what it adds to the plain pass, then its viscosity."""
    parts = []
    if ph.get("shifting", 0) > 0:
        n = int(ph.get("shifting_every", 1))
        parts.append("shifting" + (f" every {n}" if n > 1 else ""))
    if ph.get("gradient_correction", 0) > 0:
        parts.append(f"correction θ = {ph['gradient_correction']:g}"
                     + (" from the pair pass" if ph.get("correction_lag") else "")
                     + (", mean form" if ph.get("correction_form") == "mean" else ""))
    if ph.get("hydrostatic_split"):
        parts.append("hydrostatic split")
    if ph.get("wall_boundary", "dynamic") != "dynamic":
        parts.append(f"{ph['wall_boundary']} walls")
    return ", ".join(parts or ["plain"]) + f", α = {ph.get('alpha', math.nan):g}"


def _scheme_of(run: dict, sets) -> dict:
    """A manifest run's scheme: recorded, or the plain wave scheme with its overrides."""
    if run.get("scheme"):
        return run["scheme"]
    ph = dict(PLAIN_WAVE_SCHEME)
    for kv in sets:
        key, _, value = kv.partition("=")
        if key.startswith("physics.") and key[8:] in ph:
            ph[key[8:]] = yaml.safe_load(value)
    return ph


def copy(results: Path, dest: Path, config: Path, note: str = "") -> dict:
    """Copy RESULTS/tables and RESULTS/figures into DEST and write DEST/MANIFEST.json."""
    results, dest = Path(results), Path(dest)
    summaries = sorted((results / "runs").glob("*/summary.json"))
    if not summaries:
        raise SystemExit(f"publish: no runs under {results}/runs")
    # each run's entry of the config as it was run (its scene file and overrides), so that
    # the publication names its schemes after the config has moved on
    entries = yaml.safe_load(Path(config).read_text()).get("scenes") or {} \
        if Path(config).is_file() else {}
    runs = {}
    for s in summaries:
        d = json.loads(s.read_text())
        entry = entries.get(s.parent.name) or {}
        runs[s.parent.name] = {
            "engine": d.get("sph_source_hash"), "dp_m": d.get("dp_m"),
            "particles": d.get("particles"), "steps": d.get("steps"),
            "simulated_s": d.get("simulated_time_s"), "wall_s": d.get("wall_seconds"),
            "threads": d.get("threads"),
            "scene_file": entry.get("scene"), "set": list(entry.get("set") or []),
            "scheme": _run_scheme(s.parent)}
    engines = sorted({r["engine"] for r in runs.values()})
    if len(engines) != 1:
        raise SystemExit(f"publish: the runs under {results} come from {len(engines)} engines "
                         f"({', '.join(map(str, engines))}); rerun them with one")
    tmp = dest.with_name(dest.name + ".tmp")
    if tmp.exists():
        shutil.rmtree(tmp)
    for sub, pattern in (("tables", "*.csv"), ("tables", "*.md"), ("figures", "*.png"),
                         ("benchmarks", "*.tsv")):
        (tmp / sub).mkdir(parents=True, exist_ok=True)
        for f in sorted((results / sub).glob(pattern)):
            shutil.copy2(f, tmp / sub / f.name)
    manifest = {
        "engine": engines[0],
        "config": _relative(config), "config_sha256": _sha(Path(config)),
        "published_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "machine": {"system": platform.system(), "machine": platform.machine(),
                    "processor": platform.processor(), "cpu": _cpu_model(),
                    "cpus": os.cpu_count(), "python": platform.python_version()},
        "packages": {p: _version(p) for p in PACKAGES},
        "wall_s_total": round(sum(r["wall_s"] or 0.0 for r in runs.values()), 1),
        # what Snakemake measured around each simulation (start-up and output included)
        "benchmark_wall_s_total": round(sum(
            float(b["s"]) for b in (_benchmark(tmp, r) for r in runs) if b is not None), 1),
        "runs": runs,
    }
    if note:
        manifest["note"] = note
    (tmp / "MANIFEST.json").write_text(json.dumps(manifest, indent=1) + "\n")
    if dest.exists():
        shutil.rmtree(dest)
    tmp.rename(dest)
    return manifest


def _version(pkg):
    try:
        return metadata.version(pkg)
    except metadata.PackageNotFoundError:
        return None


# ---------------------------------------------------------------- formatting

def pct(x, signed=True, digits=2):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return f"{100 * x:+.{digits}f} %" if signed else f"{100 * x:.{digits}f} %"


def md_table(header, rows, align=None):
    align = align or ["---"] + ["---:"] * (len(header) - 1)
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(align) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def _count(n) -> str:
    """A count with a thin space between thousands, as the tables write them: 34 902."""
    return f"{int(n):,}".replace(",", " ")


def _read(folder: Path, name: str):
    p = folder / "tables" / name
    return pd.read_csv(p) if p.is_file() else None


def _manifest(folder: Path):
    p = folder / "MANIFEST.json"
    return json.loads(p.read_text()) if p.is_file() else None


def _scene_description(scene: str) -> str:
    raw = yaml.safe_load((ROOT / "config" / "scenes" / f"{scene}.yaml").read_text())
    return str(raw.get("description", scene))


# ---------------------------------------------------------------- the checks

def checks(folder: Path, criteria: dict):
    """Rows (scene, criterion, value) from a published folder's tables, in SCENES order."""
    rows = []
    sw, db = _read(folder, "still_water.csv"), _read(folder, "dam_break_front.csv")
    tables = {"waves": _read(folder, "waves.csv"), "currents": _read(folder, "currents.csv")}
    for scene, table in SCENES:
        if table == "still_water" and sw is not None:
            # the table holds only the probes deeper than 2h (sph.analysis.still_water)
            for c in criteria["still_water"].values():
                col = sw[c["column"]]
                rows.append((scene, c, float(col.abs().max() if c["reduce"] == "max_abs" else col.max())))
        elif table == "dam_break" and db is not None:
            for c in criteria["dam_break"].values():
                sel = db[(db["T"] <= c.get("T_max", 1e9)) & (db["T"] > c.get("T_min", -1e9))]
                rows.append((scene, c, float(sel[c["column"]].abs().max()) if len(sel) else float("nan")))
        elif table in tables and tables[table] is not None and scene in set(tables[table]["run"]):
            r = tables[table].set_index("run").loc[scene]
            for col, c in criteria[table].items():
                rows.append((scene, c, float(r[col])))
    return rows


def _ok(c, v):
    if "max" in c:
        return abs(v) <= c["max"]
    if "min" in c:
        return v >= c["min"]
    return None


def _in_unit(x, c, tol=False):
    """x in the criterion's unit; a tolerance in its shortest form, a value with a sign
    where the criterion says it has one."""
    if c.get("unit") == "m/s":
        return f"{x:.0e} m/s" if tol else f"{x:.2e} m/s"
    if c.get("unit") == "m":
        return f"{1000 * x:{'g' if tol else '.2f'}} mm"
    if c.get("relative", True) is False:
        return f"{x:{'g' if tol else '.4f'}}"
    if tol:
        return f"{100 * x:g} %"
    return pct(x, signed=c.get("signed", False), digits=2)


def _fmt(v, c):
    return _in_unit(v, c)


def _tol(c):
    if "max" in c:
        op = "<" if c.get("unit") == "m/s" else "within" if c.get("relative", True) else "<="
        return f"{op} {_in_unit(c['max'], c, tol=True)}"
    if "min" in c:
        return f">= {_in_unit(c['min'], c, tol=True)}"
    return "shown"


def _mark(ok):
    return "n/a" if ok is None else ("pass" if ok else "**fail**")


# ---------------------------------------------------------------- the blocks

def block_checks(folder, criteria):
    """Every check of the tier, one row each (docs/validation/README.md)."""
    rows = [(s, c["label"], _fmt(v, c), _tol(c), _mark(_ok(c, v)))
            for s, c, v in checks(folder, criteria)]
    return md_table(["scene", "check", "value", "tolerance", ""], rows,
                    ["---", "---", "---:", "---:", "---"])


def block_summary(folder, criteria):
    """One row a scene: each check as value (tolerance), and the verdict (README.md)."""
    man = _manifest(folder)
    by = {}
    for s, c, v in checks(folder, criteria):
        by.setdefault(s, []).append((c, v))
    rows = []
    for s, items in by.items():
        parts = [f"{c['short']}: {_fmt(v, c)}"
                 + (f" ({_tol(c).replace('within ', '≤ ')})" if "max" in c or "min" in c
                    else " (shown)") for c, v in items]
        fails = [c["short"] for c, v in items if _ok(c, v) is False]
        rows.append((f"`{s}`", "; ".join(parts), "pass" if not fails else
                     "**fails: " + ", ".join(fails) + "**"))
    bench = man.get("benchmark_wall_s_total")
    head = (f"Validation tier, engine `{man['engine']}` (`{man['config']}`, "
            f"{man['wall_s_total'] / 60:.0f} min of simulation on 2 cores"
            + (f", {bench / 60:.0f} min by Snakemake's benchmark files" if bench else "")
            + (f", published {man['published_utc'][:10]}" if man.get("published_utc") else "")
            + "). Targets are theory or, for the dam "
            "break, the digitised measurement; no Umeyama measurement is shown."
            + (f" {man['note']}" if man.get("note") else "") + "\n\n") if man else ""
    return head + md_table(["scene", "checks: value (tolerance)", "verdict"], rows,
                           ["---", "---", "---"])


def block_scenes(folder, criteria):
    """One row a scene: what it reproduces, dp, wall time, and its headline check."""
    runs = _read(folder, "runs.csv")
    headline = {}
    for s, c, v in checks(folder, criteria):
        headline.setdefault(s, f"{c['short']}: {_fmt(v, c)}")
    rows = []
    for scene, _ in SCENES:
        if runs is None or scene not in set(runs["run"]) or scene not in headline:
            continue
        r = runs.set_index("run").loc[scene]
        rows.append((f"`{scene}`", _scene_description(scene), f"{float(r['dp_m']):g} m",
                     f"{float(r['wall_s']) / 60:.1f} min", headline[scene]))
    return md_table(["scene", "what it reproduces", "dp", "wall time, 2 cores", "headline error"],
                    rows, ["---", "---", "---:", "---:", "---"])


def block_factors(folder, criteria):
    """H at 3L of each wave run beside its three factors (waves.csv; docs/method.md,
    height along the tank), so that a pass cannot rest on errors that cancel."""
    waves = _read(folder, "waves.csv")
    if waves is None:
        return "(no wave runs published)"

    def p(r, col, signed=True):
        v = r.get(col)
        return "" if v is None or pd.isna(v) else pct(float(v), signed)

    rows = []
    for _, r in waves.iterrows():
        cur = not pd.isna(r.get("growth_onto_current"))
        rows.append((f"`{r['run']}`", p(r, "H_rel_error"), p(r, "stroke_rel_to_law"),
                     p(r, "H_still_rel_error"),
                     p(r, "growth_onto_current") if cur else "",
                     p(r, "growth_less_still_decay") if cur else "",
                     (f"{p(r, 'growth_theory')} ({p(r, 'growth_theory_less_outlet')})")
                     if cur else "",
                     (f"{p(r, 'decay_on_current_per_wavelength', False)} "
                      f"({p(r, 'decay_still_same_dp', False)})") if cur
                     else p(r, "decay_per_wavelength", False),
                     (f"{p(r, 'Kr_before_opening', False)} ({p(r, 'Kr_theory_transition', False)})")
                     if cur else ""))
    return md_table(["run", "H at 3L", "stroke / law", "H_still / linear for the stroke",
                     "onto the current", "less still decay",
                     "wave action (less the outlet)",
                     "decay per L (still water, same dp)", "K_r before the opening (theory)"],
                    rows, ["---"] + ["---:"] * 8)


def _cpu_model() -> str:
    """The CPU's model name (Linux), or the platform's processor string: runs on another
    CPU model differ by the rounding of its vector code (docs/notes/wave-current-factors.md)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def _benchmark(folder: Path, run: str):
    p = folder / "benchmarks" / f"simulate_{run}.tsv"
    return pd.read_csv(p, sep="\t").iloc[0] if p.is_file() else None


def block_performance(folder, criteria):
    runs = _read(folder, "runs.csv")
    if runs is None:
        return "(no runs published)"
    rows = []
    for _, r in runs.iterrows():
        b = _benchmark(folder, r["run"])
        rows.append((f"`{r['run']}`", _count(r["particles"]),
                     _count(r["steps"]), f"{float(r['simulated_s']):.0f}",
                     f"{float(r['wall_s']):.0f}", f"{float(r['wall_s']) / float(r['simulated_s']):.1f}",
                     f"{float(r['particle_steps_per_s']) / 1e6:.2f}",
                     "" if b is None else f"{float(b['cpu_time']):.0f}",
                     "" if b is None else f"{float(b['mean_load']):.0f} %",
                     "" if b is None else f"{float(b['max_rss']):.0f}",
                     f"{100 * float(r['share_forces']):.0f} %" if "share_forces" in r else ""))
    return md_table(["run", "particles", "steps", "simulated [s]", "wall [s]",
                     "wall s per simulated s", "M particle-steps/s", "CPU [s]", "mean load",
                     "memory [MB]", "pair pass"], rows)


# the publications besides the tier, as the README and the validation page name them: label,
# what it holds, its folder
STUDIES_WHAT = "start-ups, long current runs, θ × D sweeps, absorption modes, hard cases"
CFL_WHAT = "the current scenes at CFL 0.2"
STANDING_WHAT = ("the decay on a linear standing wave periodic in x, on a disordered start, of "
                 "the scene's scheme (dp = 0.02, 0.01, 0.005 m), shifting and the correction "
                 "with shifting (0.02, 0.01 m), the other corrections and the hydrostatic "
                 "split (0.02 m), ordered starts, and the hydrostatic residue against the "
                 "depth and the amplitude")
FRONT_WHAT = ("waves alone at dp = 0.01 m with the scenes' scheme, the plain scheme "
              "(α = 0.001), shifting alone, the scheme's sums every step and every 4 steps "
              "and at α = 0.001 and 0.0005, at h = 1.7, 2.0 and 2.5 dp, and at dp = 0.0075 m "
              "at h = 2.0 and 2.5 dp; the three wave scenes at dp = 0.02 m with the scenes' "
              "scheme and the plain one; the currents at dp = 0.01 m with the plain scheme "
              "and at the other current's α; one run at a time on one machine")
# (the README's line says what each holds in fewer words than the validation page)
OTHERS = [("resolution convergence", "", CONVERGENCE),
          ("studies", "sweeps, absorption, hard cases, long runs", STUDIES),
          ("CFL 0.2 runs", "", CFL), ("standing wave", "", STANDING),
          ("scheme front", "", FRONT)]


def _duration(seconds: float) -> str:
    return f"{seconds / 60:.0f} min" if seconds < 5400 else f"{seconds / 3600:.1f} h"


def _threads(man) -> str:
    """The thread count of a publication's runs as the README says it: '1 thread', '2 threads'
    or 'mixed threads'."""
    n = {r.get("threads") for r in man["runs"].values()}
    if len(n) != 1 or None in n:
        return "mixed threads"
    k = n.pop()
    return f"{k} thread" + ("" if k == 1 else "s")


def _complete(tier, folders):
    """The manifests of the other publications when all are at the tier's engine, else None."""
    mans = [_manifest(f) for f in folders]
    if tier and all(m and m["engine"] == tier["engine"] for m in mans):
        return mans
    return None


def block_others(folder, criteria, others=None, full=FULL):
    """The other publications, each with its engine, run count and cost (README.md); whether
    together with the tier they are the full reproduction at the tier's engine; until they
    are, the earlier full reproduction where it is still published."""
    tier = _manifest(folder)
    others = OTHERS if others is None else others
    parts = []
    for label, what, f in others:
        man = _manifest(f)
        if not man:
            parts.append(f"the {label} (not published)")
            continue
        same = tier and man["engine"] == tier["engine"]
        threads = _threads(man)
        parts.append(f"the {label} (`{man['config']}`" + (f": {what}" if what else "")
                     + f"; `{man['engine']}`" + ("" if same else ", not the tier's")
                     + f", {len(man['runs'])} runs, {_duration(man['wall_s_total'])}"
                     + (f" on {threads}" if tier and threads != _threads(tier) else "") + ")")
    text = ("[docs/validation/](docs/validation/README.md) has every table and figure with "
            "its engine: the tier's, " + ", ".join(parts[:-1]) + " and " + parts[-1] + ".")
    mans = _complete(tier, [f for _, _, f in others])
    if mans:
        runs = len(tier["runs"]) + sum(len(m["runs"]) for m in mans)
        wall = tier["wall_s_total"] + sum(m["wall_s_total"] for m in mans)
        return text + (f" Together they are the full reproduction (`config/config.yaml`) at "
                       f"the tier's engine: {runs} runs, {_duration(wall)} of wall time summed.")
    fman = _manifest(full)
    if fman:
        text += (f" Until all are at the tier's engine, the earlier full reproduction stays "
                 f"(`{fman['config']}`; `{fman['engine']}`, {len(fman['runs'])} runs, "
                 f"{_duration(fman['wall_s_total'])}).")
    return text


BLOCKS = {"summary": block_summary, "factors": block_factors, "scenes": block_scenes,
          "performance": block_performance, "others": block_others}


def render_readme(text: str, folder=TIER, criteria=None) -> str:
    criteria = criteria or yaml.safe_load(CRITERIA.read_text())
    for name, fn in BLOCKS.items():
        pat = re.compile(rf"(<!-- generated:{name} begin[^>]*-->\n)(.*?)(<!-- generated:{name} end -->)",
                         re.S)
        if not pat.search(text):
            raise SystemExit(f"publish: README.md has no generated:{name} block")
        body = fn(folder, criteria)
        text = pat.sub(lambda m: m.group(1) + body + "\n" + m.group(3), text)
    return text


# the convergence table's metrics the validation page shows, with how to write them: the
# height in mm, relative quantities in %, the rest as they are
CONVERGENCE_ROWS = [("H_gauge_m", "H at 3L [mm]", 1e3), ("L_phases_m", "L [m]", 1.0),
                    ("u_crest_nrmse", "u crest NRMSE [%]", 100.0),
                    ("stroke_rel_to_law", "stroke / law − 1 [%]", 100.0),
                    ("H_still_rel_error", "H_still / linear − 1 [%]", 100.0),
                    ("growth_shortfall", "onto the current − wave action [points]", 100.0),
                    ("decay_per_wavelength", "decay per L [%]", 100.0)]


def block_convergence(folder):
    """Each series' factors at its three dp, the observed order and the extrapolated value."""
    df = _read(folder, "convergence.csv")
    if df is None:
        return ""
    def f(v, scale):
        return "" if pd.isna(v) else f"{scale * v:.4g}"

    rows = []
    for series, g in df.groupby("series", sort=False):
        for key, label, scale in CONVERGENCE_ROWS:
            r = g[g["metric"] == key]
            if r.empty:
                continue
            r = r.iloc[0]
            rows.append([f"`{series}`", label, f(r["phi_coarse"], scale),
                         f(r["phi_medium"], scale), f(r["phi_fine"], scale),
                         "" if pd.isna(r["p"]) else f"{r['p']:.2f}", f(r["phi_ext"], scale),
                         r["kind"]])
    # one header for all series when they share their spacings, else coarse / medium / fine
    spacings = df[["h_coarse", "h_medium", "h_fine"]].drop_duplicates()
    if len(spacings) == 1:
        dps = spacings.iloc[0]
        cols = [f"dp {dps['h_coarse']:g} m", f"dp {dps['h_medium']:g} m", f"dp {dps['h_fine']:g} m"]
    else:
        cols = ["coarse", "medium", "fine"]
    head = ["series", "metric", *cols, "observed order", "extrapolated", "how"]
    return md_table(head, rows, ["---", "---"] + ["---:"] * 5 + ["---"])


# the time-step pairs: each scene at its own CFL, in the tier, and at CFL 0.2 (label, analysis
# table, run in the tier, run at 0.2, whether the tier or the CFL publication holds that run)
TIME_STEP_PAIRS = [("waves alone", "waves.csv", "wave_alone", "wave_alone_cfl02", "cfl"),
                   ("waves opposing the current", "waves.csv", "wave_opposing_current",
                    "wave_opposing_current_cfl02", "cfl"),
                   ("current alone", "currents.csv", "current_alone", "current_alone_cfl02", "cfl")]
# the metrics each pair compares: column, label, scale
TIME_STEP_ROWS = {"waves.csv": [("H_rel_error", "H at 3L − theory [%]", 100.0),
                                ("L_rel_error", "L − Fenton [%]", 100.0),
                                ("Kr", "K_r [%]", 100.0),
                                ("decay_per_wavelength", "decay per L [%]", 100.0),
                                ("u_crest_nrmse", "u crest NRMSE [%]", 100.0),
                                ("u_mean_nrmse", "u mean NRMSE [%]", 100.0)],
                  "currents.csv": [("u_mean_nrmse", "profile NRMSE [%]", 100.0),
                                   ("u_depth_mean_rel_error", "depth mean − U [%]", 100.0),
                                   ("eta_3L_max_abs_m", r"max \|η\| at 3L [mm]", 1e3)]}


def _signed(v: float) -> str:
    """A difference to two decimals, with no minus sign on a zero."""
    t = f"{v:+.2f}"
    return "+0.00" if t == "-0.00" else t


def _same_machine(a: Path, b: Path) -> bool:
    """Whether two publications ran on the same CPU model and core count, as their manifests
    say; a publication is on its own machine."""
    if a == b:
        return True
    ma, mb = _manifest(a), _manifest(b)
    if not (ma and mb and ma["machine"].get("cpu")):
        return False
    return all(ma["machine"].get(k) == mb["machine"].get(k) for k in ("cpu", "cpus"))


def block_time_step(tier=TIER, cfl=CFL, pairs=TIME_STEP_PAIRS):
    """Each scene at its own CFL against the same scene at 0.2: the metrics, the steps and the
    wall time, from the published tables; pairs not yet published are left out."""
    from sph.config import load_scene   # the scene's CFL with the schema's defaults

    rows = []
    for label, table, run, run02, where in pairs:
        f02 = tier if where == "tier" else cfl
        a, b = _read(tier, table), _read(f02, table)
        ra, rb = _read(tier, "runs.csv"), _read(f02, "runs.csv")
        if any(x is None for x in (a, b, ra, rb)) or run not in set(a["run"]) \
                or run02 not in set(b["run"]):
            continue
        ma, mb = a.set_index("run").loc[run], b.set_index("run").loc[run02]
        ca, cb = ra.set_index("run").loc[run], rb.set_index("run").loc[run02]
        step = load_scene(ROOT / "config" / "scenes" / f"{ca['scene']}.yaml")["physics"]["cfl"]
        head = f"{label} (`{run}`, CFL {step:g})"
        for key, name, scale in TIME_STEP_ROWS[table]:
            rows.append([head, name, f"{scale * mb[key]:.2f}", f"{scale * ma[key]:.2f}",
                         _signed(scale * (ma[key] - mb[key]))])
            head = ""
        rows.append(["", "steps", _count(cb["steps"]), _count(ca["steps"]),
                     f"× {ca['steps'] / cb['steps']:.2f}"])
        rows.append(["", "wall [s]", f"{cb['wall_s']:.0f}", f"{ca['wall_s']:.0f}",
                     f"× {ca['wall_s'] / cb['wall_s']:.2f}" if _same_machine(tier, f02)
                     else "another CPU"])
    if not rows:
        return ""
    return md_table(["scene", "metric", "CFL 0.2", "the scene's CFL", "difference"], rows,
                    ["---", "---", "---:", "---:", "---:"])


def _runs_table(man):
    """A publication's runs from its manifest: spacing, size, simulated time and wall time."""
    rows = [[f"`{r}`", f"{d['dp_m']:g}", _count(d["particles"]),
             f"{d['simulated_s']:.0f}", f"{d['wall_s'] / 60:.1f}", d.get("threads", "")]
            for r, d in sorted(man["runs"].items())]
    return md_table(["run", "dp [m]", "particles", "simulated [s]", "wall [min]", "threads"],
                    rows)


def _section(title, what, f, tier, runs=True):
    """A publication's section of the validation page: engine, config, cost, its runs with
    their wall times, links to its tables and figures; nothing when it is not published."""
    man = _manifest(f)
    if not man and not (f / "tables").is_dir():
        return []
    eng = man["engine"] if man else "unknown"
    rel = f.relative_to(VALIDATION_PAGE.parent).as_posix()
    cfg = man["config"] if man else "unknown"
    out = [f"## {title}", "",
           f"`{cfg}`: {what}. Engine `{eng}`"
           + (" (not the tier's)" if tier and man and eng != tier["engine"] else "")
           + (f", {len(man['runs'])} runs, {_duration(man['wall_s_total'])} of simulation on "
              "2 cores" if man else "")
           + (f", published {man['published_utc']}" if man and "published_utc" in man else "")
           + f". Files: [`{rel}/`]({rel}/)"
           + (f", [`MANIFEST.json`]({rel}/MANIFEST.json)" if man else "") + "."
           + (f" {man['note'][:1].upper()}{man['note'][1:]}." if man and man.get("note")
              else ""), ""]
    if man and runs:
        out += [_runs_table(man), ""]
    out += [f"- [`{t.name}`]({rel}/tables/{t.name})" for t in sorted((f / "tables").glob("*.md"))]
    out.append("")
    figs = sorted((f / "figures").glob("*.png"))
    if figs:
        out += ["Figures: " + ", ".join(f"[`{g.stem}`]({rel}/figures/{g.name})" for g in figs), ""]
    return out


def render_validation_page(folder=TIER, full=FULL, criteria=None, conv=CONVERGENCE,
                           studies=STUDIES, cfl=CFL, standing=STANDING,
                           front=FRONT) -> str:
    criteria = criteria or yaml.safe_load(CRITERIA.read_text())
    man = _manifest(folder)
    out = ["# Validation results", "",
           "Written by `workflow/scripts/publish.py readme` from the files in this folder; "
           "do not edit by hand (docs/workflow.md, publishing).", ""]
    if man:
        out += ["## The validation tier", "",
                f"Engine `{man['engine']}`, config `{man['config']}` (sha256 "
                f"`{man['config_sha256']}`), published {man['published_utc']}, "
                f"{len(man['runs'])} runs, {man['wall_s_total'] / 60:.0f} min of simulation "
                f"on 2 cores. Files: [`tier/`](tier/), [`MANIFEST.json`](tier/MANIFEST.json)."
                + (f" {man['note']}" if man.get("note") else ""), "",
                block_checks(folder, criteria), "", "### H at 3L, factor by factor", "",
                block_factors(folder, criteria), "", "### Cost", "",
                block_performance(folder, criteria), ""]
        figs = sorted((folder / "figures").glob("*.png"))
        if figs:
            out += ["### Figures", ""]
            out += [f"- [`{f.name}`](tier/figures/{f.name})" for f in figs]
            out.append("")
        out += ["Every curve labelled theory is theory (linear, Stokes 2 or Fenton through "
                "raschii, plus U on a current); the dam-break reference is the digitised "
                "measurement of Koshizuka and Oka (1996). No Umeyama measurement is available, "
                "and none is shown.", ""]
    cman = _manifest(conv)
    if cman:
        out += ["## Resolution convergence", "",
                f"`{cman['config']}`: waves alone and on both currents at three spacings "
                f"(dp = 0.01 m is the tier's). Engine `{cman['engine']}`"
                + (" (not the tier's)" if man and cman["engine"] != man["engine"] else "")
                + f", {len(cman['runs'])} runs, {cman['wall_s_total'] / 60:.0f} min of "
                f"simulation. Observed order and extrapolated value after Celik et al. (2008); "
                f"[`convergence.md`](convergence/tables/convergence.md) has every metric and "
                f"the GCI, [`waves.csv`](convergence/tables/waves.csv) every run."
                + (f" {cman['note']}" if cman.get("note") else ""), "",
                block_convergence(conv), "", _runs_table(cman), ""]
    out += _section("The standing wave", STANDING_WHAT, standing, man)
    table = standing / "tables" / "standing_wave.md"
    if table.is_file():
        out += [table.read_text().strip(), ""]
    out += _section("The scheme front", FRONT_WHAT, front, man)
    out += _section("The studies", STUDIES_WHAT, studies, man)
    out += _section("The time-step runs", CFL_WHAT, cfl, man)
    step = block_time_step(folder, cfl)
    if step:
        out += ["### The scenes' step against CFL 0.2", "",
                "Each scene at the CFL its file sets, in the tier, and the same scene at the "
                "schema's default 0.2 (the difference is the scene's CFL less 0.2; "
                "docs/notes/step-cost.md). Wall times are compared only where both "
                "publications' manifests name the same CPU; the steps' ratio holds on any.", "", step, ""]
    se = speed_error_runs()
    if not se.empty:
        cpus = "; ".join(f"{p}: {c}" for p, c in
                         se.groupby("publication").cpu.first().sort_index().items())
        out += ["## Speed against error", "",
                "Every published wave run, one panel per scene ([`speed_vs_error.png`]"
                "(speed_vs_error.png), written with this page): the error at 3L against "
                "wall seconds per simulated second times the run's threads (the convergence "
                "runs used one thread, the tier two, whose speed-up is under 2, so the tier's "
                f"cost is an upper bound). CPUs: {cpus}.", "", block_speed_error(se), ""]
    if _complete(man, [conv, studies, cfl, standing, front]):
        out += ["The tier, the convergence study, the studies, the time-step runs, the "
                "standing wave and the scheme front together "
                "are the full reproduction, `config/config.yaml`, at engine "
                f"`{man['engine']}`.", ""]
    else:
        out += _section("The earlier full reproduction", "the convergence series, " + STUDIES_WHAT
                        + "; kept until the publications above are all at the tier's engine",
                        full, man, runs=False)
    return "\n".join(out).rstrip() + "\n"


WAVE_SCENES = ("wave_alone", "wave_following_current", "wave_opposing_current")
SPEED_FIGURE = ROOT / "docs" / "validation" / "speed_vs_error.png"


def speed_error_runs(folders=(TIER, CONVERGENCE, CFL, FRONT)) -> pd.DataFrame:
    """Every published wave run of the tier, the convergence study and the time-step runs
    (the studies change the geometry, not the scheme or the spacing): its scene,
    publication, spacing, scheme (in words, scheme_label: the one its manifest records, else
    the plain wave scheme with the overrides its config makes),
    cost and error at 3L, and which runs are the scene's default: the tier's, and a run of
    another publication at the tier's engine with no override at the tier's spacing (the
    front runs the scene's own beside its other rows, in one sitting). Cost is wall
    seconds per simulated second times the run's threads, so that the one-thread
    convergence runs and the two-thread tier share an axis (an upper bound for two threads,
    whose speed-up is under 2)."""
    rows = []
    tier, tier_se = _manifest(TIER), _read(TIER, "speed_error.csv")
    tier_dp = {} if tier_se is None else dict(zip(tier_se.scene, tier_se.dp_m))
    for folder in folders:
        man = _manifest(folder)
        se = _read(folder, "speed_error.csv")
        if man is None or se is None:
            continue
        at_tier = tier is not None and man.get("engine") == tier["engine"]
        scenes = yaml.safe_load((ROOT / man["config"]).read_text())["scenes"] \
            if (ROOT / man["config"]).is_file() else {}
        cpu = man.get("machine", {}).get("cpu") or "CPU not recorded"
        for _, r in se[se.kind == "wave"].iterrows():
            run = man["runs"].get(r.run, {})
            # the entry the run was made from: the manifest's (publications since it records
            # them), else the config's as it is now
            entry = ({"scene": run["scene_file"], "set": run.get("set") or []}
                     if run.get("scene_file") else scenes.get(r.run, {}))
            # h/dp is an axis of its own (the point's label), not a scheme (its marker): the
            # run's value as the scene file, its overrides and the schema's default give it
            sf = ROOT / entry.get("scene", f"config/scenes/{r.scene}.yaml")
            h_over_dp = (load_scene(sf, entry.get("set", []))["physics"]["h_over_dp"]
                         if sf.is_file() else math.nan)
            h = [kv for kv in entry.get("set", []) if kv.startswith("physics.h_over_dp=")]
            sets = [kv for kv in entry.get("set", []) if kv not in h]
            threads = int(run.get("threads") or 1)
            rows.append({"scene": r.scene, "run": r.run, "publication": folder.name,
                         "cpu": cpu, "dp_m": r.dp_m, "h_over_dp": h_over_dp,
                         "scheme": scheme_label(_scheme_of(run, sets)),
                         "threads": threads,
                         "cost": r.wall_s_per_simulated_s * threads, "error": r.error,
                         "default": (not sets and not h and at_tier
                                     and r.dp_m == tier_dp.get(r.scene))})
    return pd.DataFrame(rows)


def figure_speed_error(df, out=SPEED_FIGURE):
    """One panel per wave scene: |H/H_target - 1| at 3L against cost, every published run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if df.empty:
        return None
    schemes = sorted(df.scheme.unique())
    markers = {sch: "osD^v<>PXh"[i % 10] for i, sch in enumerate(schemes)}
    fig, axes = plt.subplots(1, len(WAVE_SCENES), figsize=(15, 5.5), sharey=True)
    norm = matplotlib.colors.LogNorm(vmin=df.dp_m.min() / 1.2, vmax=df.dp_m.max() * 1.2)
    for ax, scene in zip(axes, WAVE_SCENES):
        d = df[df.scene == scene]
        for sch, ds_ in d.groupby("scheme"):
            sc = ax.scatter(ds_.cost, 100 * ds_.error, c=ds_.dp_m, cmap="viridis", norm=norm,
                            marker=markers[sch], s=40, label=f"scheme: {sch}", zorder=3)
        if len(d):
            f = pareto_front(d)
            ax.plot(f.cost, 100 * f.error, "--", color="0.4", lw=0.9, zorder=2,
                    label="front (no run both cheaper and closer)")
            dd = d[d["default"]]
            ax.scatter(dd.cost, 100 * dd.error, marker="*", s=260, facecolor="none",
                       edgecolor="crimson", lw=1.3, zorder=4,
                       label="the scene's default (tier; front at the tier's engine)")
            for _, r in d.iterrows():
                ax.annotate(f"{r.dp_m:g}, {r.h_over_dp:g}", (r.cost, 100 * r.error), fontsize=7,
                            xytext=(4, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.tick_params(which="minor", labelsize=6)
        ax.margins(x=0.15)
        ax.set_title(scene.replace("_", " "), fontsize=10)
        ax.set_xlabel("wall s x threads per simulated s")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("|H / H_target - 1| at 3L [%] (SPH against the target)")
    seen = {}
    for ax in axes:
        for hd, lb in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lb, hd)
    labels, handles = list(seen), list(seen.values())
    fig.legend(handles, labels, fontsize=8, loc="upper center", ncol=2,
               bbox_to_anchor=(0.45, 0.0), frameon=False)
    cb = fig.colorbar(sc, ax=axes, label="dp [m] (labels at the points)", pad=0.01)
    cb.set_ticks(sorted(df.dp_m.unique()))
    cb.set_ticklabels([f"{v:g}" for v in sorted(df.dp_m.unique())])
    cb.minorticks_off()
    fig.suptitle("Speed against error: every published wave run of this code (labels: dp in "
                 "m, h/dp; marker: scheme); CPUs and engines per publication on the validation "
                 "page", fontsize=10)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out


def block_speed_error(df) -> str:
    """The figure's runs as a table, the front marked."""
    if df.empty:
        return ""
    on = set()
    for scene in WAVE_SCENES:
        d = df[df.scene == scene]
        if len(d):
            on |= set(pareto_front(d).index)
    rows = []
    order = df.sort_values(["scene", "dp_m", "cost"], ascending=[True, False, True])
    for i, r in order.iterrows():
        rows.append([r.scene, f"`{r.run}`", r.publication, f"{r.dp_m:g}", f"{r.h_over_dp:g}",
                     r.scheme,
                     f"{r.cost:.0f}", f"{100 * r.error:.2f}",
                     ("default" if r["default"] else "") + (" front" if i in on else "")])
    return md_table(["scene", "run", "publication", "dp [m]", "h/dp", "scheme",
                     "wall s x threads / simulated s", "error of H at 3L [%]", ""], rows,
                    ["---", "---", "---", "---:", "---:", "---", "---:", "---:", "---"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("copy")
    c.add_argument("results")
    c.add_argument("dest")
    c.add_argument("--config", required=True)
    c.add_argument("--note", default="", help="a sentence kept in MANIFEST.json and shown "
                                              "with the tables")
    sub.add_parser("readme")
    sub.add_parser("check")
    a = ap.parse_args(argv)
    if a.cmd == "copy":
        m = copy(Path(a.results), Path(a.dest), Path(a.config), a.note)
        print(f"published {len(m['runs'])} runs of engine {m['engine']} to {a.dest}")
        return 0
    new_readme = render_readme(README.read_text())
    new_page = render_validation_page()
    if a.cmd == "readme":
        README.write_text(new_readme)
        VALIDATION_PAGE.write_text(new_page)
        fig = figure_speed_error(speed_error_runs())
        print("wrote README.md and docs/validation/README.md"
              + (f" and {fig.relative_to(ROOT)}" if fig else ""))
        return 0
    stale = [p.name for p, new in ((README, new_readme), (VALIDATION_PAGE, new_page))
             if not p.is_file() or p.read_text() != new]
    if stale:
        print(f"stale: {', '.join(stale)}; run `python workflow/scripts/publish.py readme`")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
