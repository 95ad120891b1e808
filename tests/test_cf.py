"""The netCDF files pass the IOOS compliance checker at the CF version they claim.

A short run of the opposing-current scene (every part, so every part's series and
attributes are in the file) writes probes.nc and particles.nc; the checker must find no
error in either. Its warnings are listed in docs/method.md (Output)."""
import json

import pytest

from sph.analysis import open_dataset
from sph.cli import main

pytest.importorskip("compliance_checker")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cf_run")
    rc = main(["run", "config/scenes/wave_opposing_current.yaml", "--out", str(out), "--dp",
               "0.02", "--t-end", "0.1", "--snapshot-every", "0.05", "--threads", "2",
               "--checkpoint-every", "0"])
    assert rc == 0
    return out


def _report(path, spec):
    from compliance_checker.runner import CheckSuite, ComplianceChecker
    CheckSuite().load_all_available_checkers()
    rep = path.with_suffix(".cf.json")
    ComplianceChecker.run_checker(str(path), [spec], 0, "normal", output_filename=str(rep),
                                  output_format="json_new")
    return json.loads(rep.read_text())[str(path)][spec]


@pytest.mark.parametrize("name", ["probes.nc", "particles.nc"])
def test_compliance_checker_finds_no_error(run, name):
    path = run / name
    claimed = open_dataset(path).attrs["Conventions"]
    assert claimed.startswith("CF-")
    spec = "cf:" + claimed[3:]
    r = _report(path, spec)
    errors = [(p["name"], p["msgs"]) for p in r["all_priorities"]
              if p["weight"] == 3 and p["value"][0] < p["value"][1]]
    assert r["high_count"] == 0 and not errors, errors
    assert r["scored_points"] > 0.9 * r["possible_points"]


def test_time_reads_back_as_simulated_seconds(run):
    """The CF time units carry a placeholder date; the package's reader gives seconds."""
    ds = open_dataset(run / "probes.nc")
    t = ds["time"].values
    assert t.dtype.kind == "f" and t[0] == 0.0 and abs(t[-1] - 0.1) < 0.03
    assert ds["time"].attrs["units"].startswith("seconds since")
