"""The repository's own documents: links resolve, the README stays a front door, and every
number in its generated tables is the one the published tables say."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", ROOT / "CHANGELOG.md"] + sorted((ROOT / "docs").rglob("*.md"))
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def _links(path):
    text = path.read_text()
    text = re.sub(r"```.*?```", "", text, flags=re.S)   # code blocks are not links
    return [m.group(1) for m in LINK.finditer(text)]


def _broken(doc):
    """The relative links of a Markdown file whose target file does not exist."""
    return [t for t in _links(doc) if not re.match(r"[a-z]+:", t) and not t.startswith("#")
            and not (doc.parent / t.split("#", 1)[0]).exists()]


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_relative_link_resolves_to_a_file(doc):
    bad = _broken(doc)
    assert not bad, f"{doc.relative_to(ROOT)}: links to missing files: {bad}"


def test_the_link_check_finds_a_broken_link(tmp_path):
    p = tmp_path / "x.md"
    p.write_text("see [here](missing.md) and [ok](x.md#top) and [web](https://example.org)\n")
    assert _broken(p) == ["missing.md"]


def test_readme_is_a_front_door():
    text = (ROOT / "README.md").read_text()
    assert len(text) <= 12_000, len(text)
    history = re.compile("sess" + r"ion ?[0-9]|iss" + r"ue ?[0-9]|DES" + r"IGN [0-9]", re.I)
    for p in [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]:
        assert not history.search(p.read_text()), p
    dated = [d for d in (ROOT / "docs").rglob("*") if d.is_dir()
             and re.search(r"\d{4}-\d{2}-\d{2}", d.name)]
    assert not dated, dated


def test_readme_test_command_is_what_ci_runs():
    readme = (ROOT / "README.md").read_text()
    ci = (ROOT / ".ci" / "run").read_text()
    cmd = ".venv/bin/python -m pytest -q tests"
    assert cmd in readme and cmd in ci


def test_readme_tables_are_the_published_ones():
    """README.md and docs/validation/README.md equal what publish.py writes from the
    published tables (run `python workflow/scripts/publish.py readme` after publishing)."""
    r = subprocess.run([sys.executable, str(ROOT / "workflow/scripts/publish.py"), "check"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr


def test_a_changed_published_number_changes_the_readme(tmp_path):
    """The summary block follows the table it is written from."""
    import shutil

    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish

    tier = tmp_path / "tier"
    shutil.copytree(ROOT / "docs" / "validation" / "tier", tier)
    text = (ROOT / "README.md").read_text()
    before = publish.render_readme(text, folder=tier)
    waves = tier / "tables" / "waves.csv"
    lines = waves.read_text().splitlines()
    head = lines[0].split(",")
    i = head.index("H_rel_error")
    for k, line in enumerate(lines[1:], 1):
        cells = line.split(",")
        if cells[0] == "wave_alone":
            cells[i] = "0.0444"
            lines[k] = ",".join(cells)
    waves.write_text("\n".join(lines) + "\n")
    after = publish.render_readme(text, folder=tier)
    assert after != before
    assert "+4.44 %" in after and "+4.44 %" not in before


REPUBLISH = "snakemake --cores 2 publish --configfile config/validation.yaml"


def _engine_mismatch(manifest_path, root=None):
    """None when the manifest names the engine of the sph/ under root (default: the tree),
    else the message that says so and how to republish."""
    import json

    from sph.output import source_hash
    man = json.loads(Path(manifest_path).read_text())
    here = source_hash(root)
    if man["engine"] == here:
        return None
    return (f"{Path(manifest_path).relative_to(ROOT)} names engine {man['engine']}, the "
            f"sph/ in the tree is engine {here}: rerun the validation tier and republish "
            f"it with `{REPUBLISH}`")


def test_published_tier_is_from_the_engine_in_the_tree():
    """Every number the README quotes comes from docs/validation/tier, and its manifest
    must name the engine hash of the code in the tree: an engine change reruns the tier
    before it lands."""
    msg = _engine_mismatch(ROOT / "docs" / "validation" / "tier" / "MANIFEST.json")
    assert msg is None, msg


def test_the_manifest_check_fails_after_an_engine_edit(tmp_path):
    """An edited constant in a copy of sph/ gives another engine hash, and the check names
    the command that republishes; an edited comment does not."""
    import shutil
    sph = tmp_path / "sph"
    shutil.copytree(ROOT / "sph", sph, ignore=shutil.ignore_patterns("__pycache__"))
    man = ROOT / "docs" / "validation" / "tier" / "MANIFEST.json"
    kernel = sph / "core" / "physics.py"   # the one source of the kernel and the pair terms
    kernel.write_text(kernel.read_text() + "\n# a comment is not code\n")
    assert _engine_mismatch(man, root=sph) == _engine_mismatch(man)
    src = kernel.read_text()
    assert "return F(0.0)" in src
    kernel.write_text(src.replace("return F(0.0)", "return F(1e-30)", 1))
    msg = _engine_mismatch(man, root=sph)
    assert msg is not None and REPUBLISH in msg


def test_the_convergence_block_shows_each_factor_and_its_order(tmp_path):
    """The validation page's convergence table is written from convergence.csv: a series
    with a known first-order error shows its values at the three spacings, order 1 and the
    exact value extrapolated; a factor the series lacks (no current: no growth) is left out."""
    import pandas as pd

    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish
    from sph.analysis.convergence import observed_order

    h = [0.02, 0.015, 0.0075]
    rows = [{"series": "wave_alone", "metric": "decay_per_wavelength",
             **observed_order(h, [0.01 + 0.5 * x for x in h])}]
    (tmp_path / "tables").mkdir()
    pd.DataFrame(rows).to_csv(tmp_path / "tables" / "convergence.csv", index=False)
    block = publish.block_convergence(tmp_path)
    line = next(ln for ln in block.splitlines() if "decay per L" in ln)
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert cells[2:8] == ["2", "1.75", "1.375", "1.00", "1", "monotone"]
    assert "onto the current" not in block
    assert "dp 0.02 m" in block and "dp 0.0075 m" in block


def test_the_readme_names_each_publications_engine(tmp_path):
    """The README's line on the other publications names the engine, run count and cost of
    each from its MANIFEST.json and says when it is not the tier's; it calls them the full
    reproduction only when every one is at the tier's engine, and until then names the
    earlier full reproduction."""
    import json

    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish

    def manifest(name, engine, walls, threads=2):
        d = tmp_path / name
        d.mkdir()
        runs = {f"r{i}": {"engine": engine, "wall_s": w, "threads": threads}
                for i, w in enumerate(walls)}
        (d / "MANIFEST.json").write_text(json.dumps(
            {"engine": engine, "config": f"config/{name}.yaml", "runs": runs,
             "wall_s_total": sum(walls)}))
        return d

    tier = manifest("tier", "aaaa", [60.0])
    # run on one thread where the tier ran on two: the README says so
    conv = manifest("conv", "aaaa", [1800.0, 1200.0], threads=1)
    studies = manifest("studies", "bbbb", [3600.0] * 3)
    old = manifest("old", "cccc", [600.0] * 4)
    others = [("convergence", "", conv), ("studies", "sweeps", studies),
              ("cfl runs", "", tmp_path / "none")]
    block = publish.block_others(tier, {}, others=others, full=old)
    conv_part, rest = block.split(", the studies")
    assert "`aaaa`, 2 runs, 50 min on 1 thread)" in conv_part
    assert "not the tier's" not in conv_part
    assert " (`config/studies.yaml`: sweeps; `bbbb`, not the tier's, 3 runs, 3.0 h)" in rest
    assert "the cfl runs (not published)." in rest
    assert "the earlier full reproduction stays (`config/old.yaml`; `cccc`, 4 runs, 40 min)" in rest
    assert "Together" not in block
    # all at the tier's engine: the full reproduction, its runs and cost summed
    cfl = manifest("cfl", "aaaa", [1200.0])
    studies_a = manifest("studies_a", "aaaa", [3600.0] * 3)
    others = [("convergence", "", conv), ("studies", "sweeps", studies_a), ("cfl runs", "", cfl)]
    block = publish.block_others(tier, {}, others=others, full=old)
    assert block.endswith("Together they are the full reproduction (`config/config.yaml`) at the "
                          "tier's engine: 7 runs, 4.2 h of wall time summed.")
    assert "earlier" not in block and "not the tier's" not in block


def test_the_time_step_block_compares_each_scene_with_cfl_02(tmp_path):
    """The validation page's step table: the metric at both steps, their difference, the ratio
    of steps and of wall times; a pair not yet published is left out."""
    import json

    import pandas as pd

    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish

    def folder(name, waves, runs, cpu="CPU A"):
        d = tmp_path / name / "tables"
        d.mkdir(parents=True)
        pd.DataFrame(waves).to_csv(d / "waves.csv", index=False)
        pd.DataFrame(runs).to_csv(d / "runs.csv", index=False)
        (d.parent / "MANIFEST.json").write_text(json.dumps({"machine": {"cpu": cpu, "cpus": 2}}))
        return d.parent

    w = {k: 0.0 for k, _, _ in publish.TIME_STEP_ROWS["waves.csv"]}
    tier = folder("tier", [dict(w, run="wave_opposing_current", H_rel_error=-0.0646)],
                  [dict(run="wave_opposing_current", scene="wave_opposing_current",
                        steps=50000, wall_s=1000.0)])
    cfl = folder("cfl", [dict(w, run="wave_opposing_current_cfl02", H_rel_error=-0.0600)],
                 [dict(run="wave_opposing_current_cfl02", scene="wave_opposing_current",
                       steps=100000, wall_s=2500.0)])
    pairs = [("waves opposing", "waves.csv", "wave_opposing_current",
              "wave_opposing_current_cfl02", "cfl"),
             ("current alone", "currents.csv", "current_alone", "current_alone_cfl02", "cfl")]
    block = publish.block_time_step(tier, cfl, pairs)
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in block.splitlines()[2:]]
    assert rows[0][:2] == ["waves opposing (`wave_opposing_current`, CFL 0.4)",
                           "H at 3L − theory [%]"]
    assert rows[0][2:] == ["-6.00", "-6.46", "-0.46"]
    assert ["", "steps", "100 000", "50 000", "× 0.50"] in rows
    assert ["", "wall [s]", "2500", "1000", "× 0.40"] in rows
    assert not any("current alone" in r[0] for r in rows)      # not published: left out
    assert len(rows) == len(publish.TIME_STEP_ROWS["waves.csv"]) + 2
    assert publish.block_time_step(tier, cfl, pairs[1:]) == ""
    # the same runs published from another CPU: no wall-time ratio
    other = folder("other", [dict(w, run="wave_opposing_current_cfl02", H_rel_error=-0.0646)],
                   [dict(run="wave_opposing_current_cfl02", scene="wave_opposing_current",
                         steps=100000, wall_s=2500.0)], cpu="CPU B")
    rows = [[c.strip() for c in line.strip("|").split("|")]
            for line in publish.block_time_step(tier, other, pairs[:1]).splitlines()[2:]]
    assert ["", "wall [s]", "2500", "1000", "another CPU"] in rows
    assert rows[0][4] == "+0.00"                                  # no negative zero


def test_the_speed_error_block_marks_each_scenes_default_and_its_front():
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish
    df = publish.speed_error_runs()
    assert set(df.scene) == set(publish.WAVE_SCENES)
    for scene in publish.WAVE_SCENES:
        d = df[df.scene == scene]
        dd = d[d["default"]]
        # the tier's run, and the runs of the scene's own at the tier's engine and spacing in
        # other publications (the front's): one scheme, one spacing, never an older engine's
        assert (dd.publication == "tier").sum() == 1
        assert dd.scheme.nunique() == 1 and dd.dp_m.nunique() == 1
        assert not set(dd.publication) & {"convergence", "cfl"}
        assert len(d) >= 4                       # the tier's spacing and the convergence's three
    import pandas as pd
    from sph.analysis.convergence import pareto_front
    toy = pd.DataFrame({"cost": [2.0, 1.0, 3.0, 4.0], "error": [0.06, 0.05, 0.03, 0.01]})
    assert list(pareto_front(toy).index) == [1, 2, 3]     # 2.0 is both dearer and worse than 1.0


def test_a_publication_names_its_schemes_from_its_manifest_after_the_config_moves_on(tmp_path):
    """copy() records each run's config entry in MANIFEST.json, and the speed-error rows take
    the scheme from there: a run dropped from (or changed in) the config since keeps the
    scheme it was run with."""
    import json

    import yaml
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish
    res = tmp_path / "results"
    (res / "runs" / "r_shift").mkdir(parents=True)
    (res / "runs" / "r_shift" / "summary.json").write_text(json.dumps(
        {"sph_source_hash": "aaaa", "dp_m": 0.02, "wall_seconds": 10.0, "threads": 2,
         "simulated_time_s": 5.0}))
    (res / "tables").mkdir()
    pd_row = "run,kind,dp_m,scene,error,error_name,wall_s_per_simulated_s,particle_steps_per_s\n" \
             "r_shift,wave,0.02,wave_alone,0.05,x,2.0,1e6\n"
    (res / "tables" / "speed_error.csv").write_text(pd_row)
    cfg = tmp_path / "front.yaml"
    cfg.write_text(yaml.safe_dump({"scenes": {"r_shift": {
        "scene": "config/scenes/wave_alone.yaml", "dp": 0.02,
        "set": ["physics.shifting=0.05"]}}}))
    dest = tmp_path / "pub" / "front"
    publish.copy(res, dest, cfg)
    man = json.loads((dest / "MANIFEST.json").read_text())
    assert man["runs"]["r_shift"]["set"] == ["physics.shifting=0.05"]
    assert man["runs"]["r_shift"]["scheme"] is None        # no probes.nc to read it from
    cfg.write_text(yaml.safe_dump({"scenes": {}}))     # the config moves on
    df = publish.speed_error_runs(folders=(dest,))
    # no recorded scheme: the plain wave scheme with the run's overrides
    assert list(df.scheme) == ["shifting, α = 0.001"]
    # a manifest without the entries (older publications) falls back to the config: none now
    del man["runs"]["r_shift"]["scene_file"]
    (dest / "MANIFEST.json").write_text(json.dumps(man))
    assert list(publish.speed_error_runs(folders=(dest,)).scheme) == ["plain, α = 0.001"]


def test_a_publication_records_each_runs_scheme_from_its_probes(tmp_path):
    """copy() reads the resolved scene each run's probes.nc records and keeps its scheme
    keys in MANIFEST.json, so the label names what ran, whatever the scene file says now."""
    import json

    import netCDF4
    import yaml
    sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
    import publish
    from sph.config import load_scene
    res = tmp_path / "results"
    run = res / "runs" / "r"
    run.mkdir(parents=True)
    (run / "summary.json").write_text(json.dumps(
        {"sph_source_hash": "aaaa", "dp_m": 0.02, "wall_seconds": 10.0, "threads": 2,
         "simulated_time_s": 5.0}))
    cfg = load_scene("config/scenes/wave_alone.yaml", ["physics.shifting_every=4"])
    with netCDF4.Dataset(run / "probes.nc", "w") as ds:
        ds.setncattr("scene_config_json", json.dumps(cfg))
    (res / "tables").mkdir()
    (res / "tables" / "speed_error.csv").write_text(
        "run,kind,dp_m,scene,error,error_name,wall_s_per_simulated_s,particle_steps_per_s\n"
        "r,wave,0.02,wave_alone,0.05,x,2.0,1e6\n")
    conf = tmp_path / "c.yaml"
    conf.write_text(yaml.safe_dump({"scenes": {}}))
    dest = tmp_path / "pub"
    publish.copy(res, dest, conf)
    rec = json.loads((dest / "MANIFEST.json").read_text())["runs"]["r"]["scheme"]
    assert rec["shifting_every"] == 4 and rec["gradient_correction"] == \
        cfg["physics"]["gradient_correction"]
    ph = cfg["physics"]
    want = (f"shifting every 4, correction θ = {ph['gradient_correction']:g} from the pair "
            f"pass, α = {ph['alpha']:g}")
    assert list(publish.speed_error_runs(folders=(dest,)).scheme) == [want]
    assert publish.scheme_label({"alpha": 0.01}) == "plain, α = 0.01"
