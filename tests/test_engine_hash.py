"""The engine hash names the code that ran: prose edits leave it, code edits change it."""
import shutil
from pathlib import Path

from sph.output import source_hash

SPH = Path(__file__).resolve().parents[1] / "sph"


def _copy(tmp_path):
    dst = tmp_path / "sph"
    shutil.copytree(SPH, dst, ignore=shutil.ignore_patterns("__pycache__"))
    return dst


def test_comments_and_docstrings_do_not_change_the_engine_hash(tmp_path):
    dst = _copy(tmp_path)
    h0 = source_hash(dst)
    assert h0 == source_hash(SPH)
    f = dst / "core" / "kernel.py"
    src = f.read_text()
    f.write_text('"""A reworded docstring."""\n# a new comment\n\n' + src.split('"""', 2)[2]
                 .replace("\n", "\n\n", 3))
    assert source_hash(dst) == h0


def test_a_changed_constant_changes_the_engine_hash(tmp_path):
    dst = _copy(tmp_path)
    h0 = source_hash(dst)
    f = dst / "core" / "kernel.py"
    src = f.read_text()
    assert "return 7.0 / (4.0 * math.pi * h * h)" in src
    f.write_text(src.replace("return 7.0 / (4.0 * math.pi * h * h)",
                             "return 7.0 / (4.0 * math.pi * h * h) * 1.0"))
    assert source_hash(dst) != h0


def test_the_analysis_and_the_command_line_are_not_part_of_the_engine(tmp_path):
    dst = _copy(tmp_path)
    h0 = source_hash(dst)
    for rel in ("analysis/waves.py", "cli.py", "bench.py"):
        f = dst / rel
        f.write_text(f.read_text() + "\nEXTRA = 1\n")
    assert source_hash(dst) == h0
    f = dst / "solver.py"
    f.write_text(f.read_text() + "\nEXTRA = 1\n")
    assert source_hash(dst) != h0


def test_a_scene_keys_help_text_is_prose(tmp_path):
    dst = _copy(tmp_path)
    h0 = source_hash(dst)
    f = dst / "config.py"
    src = f.read_text()
    assert 'doc="particle spacing [m]"' in src
    f.write_text(src.replace('doc="particle spacing [m]"', 'doc="spacing of the lattice [m]"'))
    assert source_hash(dst) == h0
    f.write_text(src.replace('Num(0.01, 0.001, 0.1, lo_open=True, doc="particle spacing [m]")',
                             'Num(0.02, 0.001, 0.1, lo_open=True, doc="particle spacing [m]")'))
    assert source_hash(dst) != h0
