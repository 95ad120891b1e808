"""The full reproduction (config/config.yaml) is published in configs that each rerun in one
sitting; these tests keep the full config the union of them, entry for entry."""
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import publish  # noqa: E402


def _load(name):
    return yaml.safe_load((ROOT / "config" / name).read_text())


FULL = _load("config.yaml")
PARTS = {name: _load(name) for name, _ in publish.PUBLICATIONS}


def test_the_full_config_is_the_union_of_the_published_configs():
    union = {}
    for name, cfg in PARTS.items():
        for run, entry in cfg["scenes"].items():
            assert run not in union, f"{run} is in two published configs"
            union[run] = entry
    assert sorted(union) == sorted(FULL["scenes"]), (
        "config/config.yaml and the published configs name different runs: "
        f"only in config.yaml {sorted(set(FULL['scenes']) - set(union))}, "
        f"only in a published config {sorted(set(union) - set(FULL['scenes']))}")
    for run, entry in union.items():
        assert entry == FULL["scenes"][run], f"{run} differs from config/config.yaml's entry"


@pytest.mark.parametrize("name", list(PARTS))
def test_each_published_config_has_its_own_results_and_publish_folder(name):
    cfg = PARTS[name]
    others = [c for n, c in PARTS.items() if n != name]
    assert cfg["results"] not in {c["results"] for c in others} | {FULL["results"]}
    assert cfg["publish"] == dict(publish.PUBLICATIONS)[name].relative_to(ROOT).as_posix()
    assert cfg.get("effective_region") == FULL.get("effective_region")


def test_a_run_left_out_of_every_published_config_fails_the_union(monkeypatch):
    """The check is not vacuous: a run added to the full config alone is caught."""
    full = dict(FULL, scenes=dict(FULL["scenes"], extra=FULL["scenes"]["still_water"]))
    monkeypatch.setitem(globals(), "FULL", full)
    with pytest.raises(AssertionError, match="extra"):
        test_the_full_config_is_the_union_of_the_published_configs()
