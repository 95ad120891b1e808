"""The benchmark's scheme comparison (bench --scene --scheme): both schemes timed on the
same scene, interleaved, and their step ratio reported (no timing is asserted here)."""
import json
import math

import pytest

from sph.cli import main


def test_bench_times_a_scheme_beside_the_scene(tmp_path):
    out = tmp_path / "b.json"
    rc = main(["bench", "--scene", "config/scenes/standing_wave.yaml", "--dp", "0.0345",
               "--steps", "3", "--repeats", "2", "--threads", "1", "--json", str(out),
               "--scheme", "physics.wall_boundary=extrapolated",
               "--scheme", "physics.shifting=0.05"])
    assert rc == 0
    row = json.loads(out.read_text())[0]
    assert row["scheme"] == ["physics.wall_boundary=extrapolated", "physics.shifting=0.05"]
    assert len(row["scheme_wall_s_all"]) == 2 and len(row["wall_s_all"]) == 2
    assert math.isfinite(row["scheme_step_ratio"]) and row["scheme_step_ratio"] > 0
    assert row["scheme_wall_s_per_simulated_s"] > 0
    # each stage's time a step, for both
    from sph.bench import STAGES
    for key in ("stages_ms_per_step", "scheme_stages_ms_per_step"):
        st = row[key]
        assert list(st) == list(STAGES) and all(v >= 0 for v in st.values())
        assert st["pair pass"] > 0


def test_bench_scheme_needs_a_scene():
    with pytest.raises(SystemExit, match="--scheme needs --scene"):
        main(["bench", "--particles", "2000", "--steps", "1", "--repeats", "1",
              "--scheme", "physics.shifting=0.05"])


def test_bench_refuses_a_bad_scheme_before_building(monkeypatch, capsys):
    import sph.solver

    def no_build(*args, **kwargs):
        raise AssertionError("a Simulation was built before the bad --scheme was refused")
    monkeypatch.setattr(sph.solver, "Simulation", no_build)
    rc = main(["bench", "--scene", "config/scenes/standing_wave.yaml", "--dp", "0.0345",
               "--steps", "1", "--repeats", "1", "--scheme", "physics.shifting=-1"])
    assert rc != 0
    assert "physics.shifting = -1.0 is out of range" in capsys.readouterr().err
    with pytest.raises(SystemExit, match="do not combine"):
        main(["bench", "--scene", "config/scenes/standing_wave.yaml", "--against", ".",
              "--scheme", "physics.shifting=0.05"])
