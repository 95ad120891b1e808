"""User-supplied Umeyama measurements: schema checks and the NRMSE against them."""
import numpy as np
import pytest

from sph.analysis.measured import MeasuredDataError, load_measured, nrmse_against


def test_no_folder_means_no_measurements(tmp_path):
    assert load_measured("wave_alone", tmp_path) is None


def test_schema_is_checked_and_profiles_compared(tmp_path):
    (tmp_path / "current_alone.csv").write_text(
        "# digitised from a figure\nz_m,u_mean_m_s\n0.27,0.081\n0.03,0.075\n0.15,0.080\n")
    df = load_measured("current_alone", tmp_path)
    assert list(df.z_m) == [0.03, 0.15, 0.27]           # sorted by height
    assert df.u_crest_m_s.isna().all()                  # absent columns are NaN
    z = np.array([0.03, 0.15, 0.27])
    u = np.array([0.075, 0.080, 0.081])
    assert nrmse_against(z, u, df.z_m, df.u_mean_m_s, 0.08) == pytest.approx(0.0, abs=1e-12)
    assert nrmse_against(z, u + 0.008, df.z_m, df.u_mean_m_s, 0.08) == pytest.approx(0.1)
    (tmp_path / "wave_alone.csv").write_text("z_m,u_max\n0.1,0.2\n")
    with pytest.raises(MeasuredDataError, match="u_max"):
        load_measured("wave_alone", tmp_path)
