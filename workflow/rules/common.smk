import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir)))
from sph.output import source_hash  # noqa: E402

RESULTS = config["results"]
SPH_HASH = source_hash()
PY = sys.executable


def run_args(wc):
    s = config["scenes"][wc.scene]
    a = []
    for key, opt in (("dp", "--dp"), ("t_end", "--t-end"), ("snapshot_every", "--snapshot-every")):
        if key in s:
            a += [opt, str(s[key])]
    for kv in s.get("set", []):
        a += ["--set", kv]
    return " ".join(a)


wildcard_constraints:
    scene="[A-Za-z0-9_]+",
