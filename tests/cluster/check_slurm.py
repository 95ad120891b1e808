"""Checks of the SLURM step (tests/cluster/slurm_smoke.sh).

    python tests/cluster/check_slurm.py SNAKEMAKE_LOG SLURM_RESULTS LOCAL_RESULTS

1. Every job Snakemake submitted (the "submitted with SLURM jobid N" lines of its log) is
   known to the accounting (sacct) as COMPLETED with exit code 0:0.
2. Every table of the SLURM run equals the local run's: the same rows and columns, text
   equal, numbers equal to 1e-9 relative, except the columns that time the run.
Prints one line per check and exits 1 on any failure.
"""
from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd

TIMING = {"wall_s", "particle_steps_per_s", "wall_s_per_simulated_s", "wall_seconds"}


def is_timing(col: str) -> bool:
    """A column of measured time (wall seconds, rates, each stage's share of the wall
    time), which differs between any two runs; everything else must be equal."""
    return col in TIMING or col.startswith("share_")


def slurm_jobs(log: Path) -> list[str]:
    return re.findall(r"submitted with SLURM jobid (\d+)", log.read_text())


def sacct_states(ids: list[str]) -> dict[str, tuple[str, str]]:
    out = subprocess.run(["sacct", "-n", "-P", "-X", "-j", ",".join(ids),
                          "--format=JobID,JobName,State,ExitCode,Elapsed"],
                         capture_output=True, text=True, check=True).stdout
    states = {}
    for line in out.splitlines():
        jid, name, state, code, elapsed = line.split("|")
        states[jid] = (name, state, code, elapsed)
    return states


def compare_tables(a: Path, b: Path) -> list[str]:
    problems = []
    names = sorted(p.name for p in (a / "tables").glob("*.csv"))
    if not names:
        return [f"no tables under {a}/tables"]
    for name in names:
        other = b / "tables" / name
        if not other.is_file():
            problems.append(f"{name}: missing from the local run")
            continue
        x, y = pd.read_csv(a / "tables" / name), pd.read_csv(other)
        if list(x.columns) != list(y.columns) or len(x) != len(y):
            problems.append(f"{name}: columns or rows differ")
            continue
        for col in x.columns:
            if is_timing(col):
                continue
            for u, v in zip(x[col], y[col]):
                if isinstance(u, float) and isinstance(v, float):
                    if math.isnan(u) and math.isnan(v):
                        continue
                    if not math.isclose(u, v, rel_tol=1e-9, abs_tol=1e-12):
                        problems.append(f"{name}: {col} {u!r} != {v!r}")
                        break
                elif str(u) != str(v):
                    problems.append(f"{name}: {col} {u!r} != {v!r}")
                    break
        print(f"table {name}: {len(x)} rows equal to the local run's")
    return problems


def main(log, slurm_results, local_results) -> int:
    ids = slurm_jobs(Path(log))
    problems = [] if ids else ["no SLURM job was submitted"]
    if ids:
        states = sacct_states(ids)
        for jid in ids:
            name, state, code, elapsed = states.get(jid, ("?", "MISSING", "?", "?"))
            print(f"sacct job {jid} {name}: {state} {code} ({elapsed})")
            if state != "COMPLETED" or code != "0:0":
                problems.append(f"job {jid} ({name}): {state} {code}")
        print(f"{len(ids)} SLURM jobs, {sum(states.get(j, ('', ''))[1] == 'COMPLETED' for j in ids)} "
              "completed")
    problems += compare_tables(Path(slurm_results), Path(local_results))
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
