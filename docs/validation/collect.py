"""Copy a finished (or partial) workflow run into a documented folder under docs/validation/.

Usage: python docs/validation/collect.py RESULTS_DIR OUT_DIR [--command "..."] [--log FILE]

Copies tables (csv, md), figures (png), each run's summary.json and the Snakemake benchmark
files, then writes OUT_DIR/INDEX.md: the engine commit (from the git checkout that holds
RESULTS_DIR), the command, the jobs' wall seconds from their benchmark files, and which
configured runs have no result yet (a partial reproduction says so on its first line).
The probe and particle files (netCDF) are not copied: the commands rebuild them.
"""
from __future__ import annotations

import argparse
import csv
import shutil
import subprocess
from pathlib import Path


def git_commit(path: Path) -> str:
    try:
        return subprocess.run(["git", "-C", str(path), "rev-parse", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except (subprocess.CalledProcessError, FileNotFoundError):
        return "unknown"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--command", default="snakemake --cores 2")
    ap.add_argument("--config", type=Path, default=None,
                    help="the workflow config, to list runs that have no result yet")
    a = ap.parse_args(argv)
    res, out = a.results.resolve(), a.out
    out.mkdir(parents=True, exist_ok=True)
    for sub, pats in (("tables", ("*.csv", "*.md")), ("figures", ("*.png",)),
                      ("benchmarks", ("*.tsv",))):
        (out / sub).mkdir(exist_ok=True)
        for pat in pats:
            for f in sorted((res / sub).glob(pat)):
                shutil.copy2(f, out / sub / f.name)
    runs = sorted(p.parent.name for p in (res / "runs").glob("*/summary.json"))
    (out / "runs").mkdir(exist_ok=True)
    for r in runs:
        (out / "runs" / r).mkdir(exist_ok=True)
        shutil.copy2(res / "runs" / r / "summary.json", out / "runs" / r / "summary.json")
    rows = []
    for f in sorted((res / "benchmarks").glob("*.tsv")):
        with open(f) as fh:
            rec = next(csv.DictReader(fh, delimiter="\t"), None)
        if rec:
            rows.append((f.stem, float(rec["s"]), float(rec["cpu_time"])))
    missing = []
    if a.config is not None:
        import yaml
        cfg = yaml.safe_load(open(a.config))
        missing = [s for s in cfg.get("scenes", {}) if s not in runs]
    total = sum(r[1] for r in rows)
    lines = [
        ("# Workflow reproduction" if not missing else
         f"# Workflow reproduction: PARTIAL, {len(missing)} configured runs have no result"),
        "",
        f"- Engine commit: `{git_commit(res.parent)}`",
        f"- Command: `{a.command}`",
        f"- Jobs with a benchmark file: {len(rows)}; their wall seconds add up to {total:.0f} s "
        f"({total / 3600:.2f} h)",
        f"- Runs with a result: {len(runs)}" + (f"; without: {', '.join(missing)}"
                                               if missing else ""),
        "",
        "| job | wall [s] | cpu [s] |",
        "|---|---:|---:|",
    ] + [f"| {j} | {s:.0f} | {c:.0f} |" for j, s, c in rows]
    (out / "INDEX.md").write_text("\n".join(lines) + "\n")
    print(f"{out}: {len(runs)} runs, {len(rows)} benchmarks, {total:.0f} s")


if __name__ == "__main__":
    main()
