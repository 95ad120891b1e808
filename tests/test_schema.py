"""The JSON Schema of the scene keys: made from the definitions that validate, committed,
and every scene file passes it."""
import json
from pathlib import Path

import jsonschema
import pytest
import yaml

from sph.cli import main
from sph.schema import dumps, scene_schema

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "config" / "scenes").rglob("*.yaml"))


def test_committed_schema_is_the_generated_one():
    assert (ROOT / "config" / "scene.schema.json").read_text() == dumps(), \
        "run: python -m sph schema --out config/scene.schema.json"


def test_schema_cli_prints_it(capsys):
    assert main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out) == scene_schema()


@pytest.mark.parametrize("scene", SCENES, ids=lambda p: str(p.relative_to(ROOT / "config")))
def test_every_scene_passes_the_schema_and_points_to_it(scene):
    schema = scene_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.validate(yaml.safe_load(scene.read_text()), schema)
    first = scene.read_text().splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=")
    target = (scene.parent / first.split("=", 1)[1]).resolve()
    assert target == (ROOT / "config" / "scene.schema.json").resolve()


@pytest.mark.parametrize("edit", [
    lambda s: s["physics"].update({"h_ovr_dp": 2.5}),          # a misspelt key
    lambda s: s["physics"].update({"h_over_dp": 9.0}),         # out of range
    lambda s: s["parts"]["current"].update({"ramp": "linear"}),  # not a choice
    lambda s: s.update({"tanks": {}}),                          # a misspelt section
])
def test_a_bad_scene_fails_the_schema(edit):
    s = yaml.safe_load((ROOT / "config/scenes/wave_opposing_current.yaml").read_text())
    edit(s)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(s, scene_schema())
