"""ParaView files and animations from a run's particle snapshots."""
import numpy as np
import pytest
from sph.analysis import open_dataset

from sph.cli import main
from sph.export import read_pvd


@pytest.fixture(scope="module")
def snap_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("snaps")
    rc = main(["run", "config/scenes/still_water.yaml", "--out", str(out), "--dp", "0.04",
               "--t-end", "0.3", "--snapshot-every", "0.1", "--threads", "1",
               "--checkpoint-every", "0"])
    assert rc == 0
    return out


def test_vtk_export_reads_back_as_the_snapshots(snap_run, tmp_path):
    import meshio

    assert main(["export", str(snap_run), "--vtk", str(tmp_path / "vtk")]) == 0
    ds = open_dataset(snap_run / "particles.nc")
    entries = read_pvd(tmp_path / "vtk" / "particles.pvd")
    assert [t for t, _ in entries] == pytest.approx(ds["time"].values.tolist())
    assert len(entries) == ds.sizes["time"] >= 3
    for i, (_, f) in enumerate(entries):
        m = meshio.read(f)
        snap = ds.isel(time=i)
        np.testing.assert_array_equal(m.points[:, 0], snap["x"].values)
        np.testing.assert_array_equal(m.points[:, 2], snap["z"].values)
        assert np.all(m.points[:, 1] == 0.0)
        for name in ("u", "w", "rho", "p"):
            np.testing.assert_array_equal(m.point_data[name], snap[name].values)
        np.testing.assert_array_equal(m.point_data["kind"], snap["kind"].values)
        np.testing.assert_array_equal(m.point_data["velocity"][:, 2], snap["w"].values)
        assert m.cells[0].type == "vertex" and len(m.cells[0].data) == ds.sizes["particle"]


def test_vtk_export_opens_in_vtk_where_it_is_installed(snap_run, tmp_path):
    vtk = pytest.importorskip("vtk")
    main(["export", str(snap_run), "--vtk", str(tmp_path / "vtk")])
    _, f = read_pvd(tmp_path / "vtk" / "particles.pvd")[-1]
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(f))
    r.Update()
    grid = r.GetOutput()
    ds = open_dataset(snap_run / "particles.nc")
    assert grid.GetNumberOfPoints() == ds.sizes["particle"]
    assert grid.GetPointData().GetArray("rho") is not None


def test_animation_has_a_frame_a_snapshot(snap_run, tmp_path):
    from PIL import Image

    out = tmp_path / "rho.gif"
    assert main(["animate", str(snap_run), "--out", str(out), "--field", "rho"]) == 0
    with Image.open(out) as im:
        assert im.n_frames == open_dataset(snap_run / "particles.nc").sizes["time"]


def test_export_without_snapshots_says_how_to_get_them(tmp_path, capsys):
    (tmp_path / "run").mkdir()
    assert main(["export", str(tmp_path / "run"), "--vtk", str(tmp_path / "v")]) != 0
    assert "--snapshot-every" in capsys.readouterr().err


def test_a_frame_has_the_aspect_of_what_it_draws(snap_run, tmp_path):
    """Still water in a 2 m x 0.4 m tank: the frame is wide and low, the region asked for
    with --xlim / --zlim sets it instead."""
    from PIL import Image

    from sph.export import frame_size

    w, h, aw = frame_size((0.0, 7.0), (0.0, 0.35))
    assert w == pytest.approx(10.0) and (h - 1.0) / aw == pytest.approx(0.05)
    w, h, aw = frame_size((0.0, 0.6), (0.0, 1.2))        # a tall tank: limited in height
    assert h == pytest.approx(6.0) and (h - 1.0) / aw == pytest.approx(2.0)
    wide, tall = tmp_path / "wide.gif", tmp_path / "tall.gif"
    assert main(["animate", str(snap_run), "--out", str(wide), "--field", "p"]) == 0
    assert main(["animate", str(snap_run), "--out", str(tall), "--field", "p",
                 "--xlim", "0", "0.3", "--zlim", "0", "0.3"]) == 0
    with Image.open(wide) as a, Image.open(tall) as b:
        assert a.size[0] > 3 * a.size[1]
        assert b.size[0] < 1.6 * b.size[1]
    assert main(["animate", str(snap_run), "--out", str(tmp_path / "bad.gif"),
                 "--xlim", "1", "0"]) != 0
