"""A coarse wave-alone run: the piston must make the wave it is asked for.

dp = 0.02 m is H/dp = 1.2, far too coarse for the 5 % target (waves decay along the tank at
this resolution), so the height tolerance is wide; but a transfer function off by Q or Q^2,
a sign error in the absorption law or a dead paddle all fall outside it, and the wavelength
from the gauge phases must match Fenton's within 2 % at any resolution.
"""
import math

import numpy as np
import pytest
from sph.analysis import open_dataset

from sph import theory
from sph.analysis.waves import gauge_harmonics, reflection, wavelength_from_phases
from sph.cli import main


@pytest.fixture(scope="module")
def wave_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("wave_alone")
    rc = main(["run", "config/scenes/wave_alone.yaml", "--out", str(out), "--dp", "0.02",
               "--t-end", "11", "--threads", "2"])
    assert rc == 0
    return open_dataset(out / "probes.nc")


def test_piston_generates_target_height_and_fenton_wavelength(wave_run):
    rows = [r for r in gauge_harmonics(wave_run, 1.0, 0.30) if np.isfinite(r["H1"])]
    near = [r for r in rows if r["x"] <= 1.4]
    assert len(near) >= 3 and len(rows) >= 6
    H = np.array([r["H1"] for r in near])
    assert np.all((H > 0.75 * 0.0234) & (H < 1.05 * 0.0234)), H
    L = wavelength_from_phases([r["x"] for r in rows], [r["B1"] for r in rows])
    assert L == pytest.approx(theory.FentonCurrent(0.0234, 1.0, 0.30).L, rel=0.02)


def test_paddle_stays_bounded(wave_run):
    x = wave_run["paddle_x"].values
    stroke = 0.5 * 0.0234 / theory.piston_transfer(theory.wavenumber(2 * math.pi, 0.3), 0.3)
    # the oscillation is the linear stroke; the slow offset must stay well inside d/2
    assert np.max(np.abs(x)) < 0.5 * 0.30 - 1e-6
    assert abs(wave_run["paddle_x_mean"].values[-1]) < 0.10


def test_paddle_drives_the_stroke_its_law_asks_for(wave_run):
    """The face gauge must read the outgoing wave as it is: a gauge whose kernel reaches the
    paddle's particles (3 dp from the face) reads it low, and the absorption then drives a
    stroke 5 % (dp = 0.02 m) to 7 % (0.01 m) longer than the law's; at 2h + dp with the
    target taken where the gauge is, the stroke is within 1 % (docs/notes/paddle-face-gauge.md)."""
    from sph.analysis.along import paddle_stroke
    k = theory.wavenumber(2 * math.pi, 0.30)
    law = 0.0234 / theory.piston_transfer(k, 0.30)
    S = paddle_stroke(wave_run, 1.0, 5.0, 11.0)
    assert S / law - 1.0 == pytest.approx(0.0, abs=0.025)
