"""Scene configuration: defaults, overrides, and refusal of bad input before a run."""
import pytest

from sph.cli import main
from sph.config import ConfigError, load_scene, validate

SCENES = "config/scenes"


def test_defaults_fill_a_minimal_scene():
    cfg = validate({"tank": {"length": 1.0}, "fluid": {"depth": 0.2}})
    assert cfg["physics"]["h_over_dp"] == 2.0
    assert cfg["physics"]["shepard_every"] == 0 and cfg["physics"]["delta"] == 0.1
    assert cfg["fluid"]["x1"] is None


@pytest.mark.parametrize("raw, words", [
    ({"physics": {"kapa": 10}}, ["physics.kapa", "allowed keys"]),
    ({"fluid": {"depth": -0.3}}, ["fluid.depth", "(0, 50]"]),
    ({"physics": {"cfl": 0.9}}, ["physics.cfl", "(0, 0.5]"]),
    ({"resolution": {"dp": 0.0}}, ["resolution.dp", "(0.001, 0.1]"]),
    ({"physics": {"shepard_every": 2.5}}, ["physics.shepard_every", "integer"]),
    ({"fluid": {"depth": 0.3}, "tank": {"height": 0.2}}, ["fluid.depth", "tank.height"]),
    ({"resolution": {"dp": 0.1}, "fluid": {"depth": 0.3}}, ["fluid.depth", "dp <="]),
    ({"probes": {"gauges": [{"id": "a", "x": 9.0}]}}, ["probes.gauges[0].x", "outside"]),
])
def test_bad_scene_is_refused_with_key_and_limit(raw, words):
    with pytest.raises(ConfigError) as e:
        validate(raw)
    for w in words:
        assert w in str(e.value)


def test_yaml_exponent_string_is_read_as_number():
    cfg = validate({"resolution": {"dp": "5e-3"}})
    assert cfg["resolution"]["dp"] == 0.005


def test_overrides_and_direct_values(tmp_path):
    cfg = load_scene(f"{SCENES}/still_water.yaml", ["physics.alpha=0.02"],
                     **{"resolution.dp": 0.02, "run.t_end": None})
    assert cfg["physics"]["alpha"] == 0.02
    assert cfg["resolution"]["dp"] == 0.02
    assert cfg["run"]["t_end"] == 10.0


def test_cli_refuses_unknown_key_before_running(tmp_path, capsys):
    rc = main(["run", f"{SCENES}/still_water.yaml", "--out", str(tmp_path / "o"),
               "--set", "physics.nope=1"])
    assert rc == 2
    assert "physics.nope" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_yaml_off_is_the_string_off_for_a_choice():
    cfg = validate({"parts": {"piston": {"absorption": False}}})
    assert cfg["parts"]["piston"]["absorption"] == "off"
    with pytest.raises(ConfigError, match="parts.piston.absorption"):
        validate({"parts": {"piston": {"absorption": "sponge"}}})


def test_parts_are_optional_sections():
    cfg = validate({})
    assert cfg["parts"]["piston"] is None and cfg["parts"]["sponge"] is None
    with pytest.raises(ConfigError, match="parts.piston.Hs"):
        validate({"parts": {"piston": {"Hs": 0.02}}})


@pytest.mark.parametrize("scene", ["current_alone", "wave_following_current",
                                   "wave_opposing_current"])
def test_current_scenes_start_with_the_seiche_ramp_and_hold_a_window(scene):
    """With no --set, the current scenes start with the seiche ramp and no lid, and run long
    enough that the window at 3L holds 10 periods after the ramp (current alone: 10 s)."""
    from sph.analysis.waves import window
    from sph.parts.current import seiche_period

    cfg = load_scene(f"config/scenes/{scene}.yaml")
    cur = cfg["parts"]["current"]
    assert cur["ramp"] == "seiche" and cur["rigid_lid"] is False
    t0 = seiche_period(cfg["tank"]["length"], cfg["fluid"]["depth"])
    assert t0 == pytest.approx(11.31, abs=0.01)
    t_end = cfg["run"]["t_end"]
    if "piston" in cfg["parts"] and not cfg["parts"]["piston"].get("at_rest", False):
        a, b = window(1.0, 4.119, cfg["fluid"]["depth"], cur["U"], t_end, t_ready=t0)
        assert b - a >= 10.0 - 1e-9, (a, b)
    else:
        assert t_end - (t0 + 5.0) >= 10.0
