"""The ParaView series of a run: snapshots.pvd + vtk/*.vtu.

Two readers: sedrans.vtk (follows the VTK XML schema, numpy only; always
runs) and VTK's own vtkXMLUnstructuredGridReader (Debian python3-vtk9;
skipped with a message where it is not installed).
"""

import math
import struct

import numpy as np
import pytest

import sedrans
from sedrans.vtk import VtkFormatError, read_vtu

GRAIN_ARRAYS = {"velocity": 3, "angular_velocity": 3, "fluid_velocity": 3, "diameter": 1, "fixed": 1, "contacts": 1,
                "tag": 1}
FLUID_ARRAYS = {"fluid_velocity": 3, "u": 1, "l": 1, "tau_f": 1, "tau_p": 1, "phi": 1, "z_above_bed": 1}


def _series(transport_dir):
    run = sedrans.open_run(transport_dir)
    assert run.has_snapshots
    return run, run.snapshots


def test_series_times_are_the_clock_of_the_time_series(transport_dir):
    run, s = _series(transport_dir)
    interval = run.scene["transport"]["vtk_interval"]
    g = s.times("grains")
    assert g == s.times("fluid")
    assert len(g) == run.summary["vtk_snapshots"]
    # the first snapshot at the first sample after the flow starts (not
    # after the bed preparation), then every vtk_interval; each at a time of
    # timeseries.dat, the same number
    ts = run.timeseries["t"].to_numpy()
    assert g[0] == ts[0]
    assert set(g) <= set(ts)
    np.testing.assert_allclose(np.diff(g), interval, rtol=0, atol=run.scene["transport"]["sample_interval"] + 1e-9)
    assert g[-1] <= run.timeseries["t"].iloc[-1] + 1e-9
    for e in s.entries:
        assert e.file.is_file()
        assert math.isclose(read_vtu(e.file).time, e.time, rel_tol=0, abs_tol=1e-12)
        assert e.part == (0 if e.name == "grains" else 1)


def test_grain_snapshot_holds_every_grain_with_its_arrays(transport_dir):
    run, s = _series(transport_dir)
    g = read_vtu(s.files("grains")[-1])
    for name, comps in GRAIN_ARRAYS.items():
        a = g.point_data[name]
        assert a.shape == ((g.number_of_points, comps) if comps > 1 else (g.number_of_points,)), name
    mobile = g.point_data["fixed"] == 0
    assert mobile.sum() == run.summary["grains"]
    assert (g.types == 1).all() and len(g.types) == g.number_of_points
    d = g.point_data["diameter"]
    assert 0.5 < d.min() and d.max() < 1.5
    # a bed is in contact: most grains touch others; fixed grains feel no fluid
    assert np.median(g.point_data["contacts"]) >= 2
    assert (g.point_data["fluid_velocity"][~mobile] == 0).all()
    assert (g.point_data["fluid_velocity"][:, 1:] == 0).all()
    tags = g.point_data["tag"]
    assert len(np.unique(tags)) == len(tags)


def test_fluid_snapshot_is_a_line_along_z_with_the_column_fields(transport_dir):
    run, s = _series(transport_dir)
    f = read_vtu(s.files("fluid")[-1])
    for name, comps in FLUID_ARRAYS.items():
        assert name in f.point_data, name
    z = f.points[:, 2]
    assert (np.diff(z) > 0).all() and (f.points[:, :2] == 0).all()
    assert list(f.types) == [4] and f.offsets[-1] == f.number_of_points
    u = f.point_data["u"]
    np.testing.assert_array_equal(f.point_data["fluid_velocity"][:, 0], u)
    assert u[-1] > u[0] and u[-1] > 0
    # far above the grains the fluid carries all the stress: tau_f -> 1
    assert abs(f.point_data["tau_f"][-1] - 1.0) < 1e-3
    phi = f.point_data["phi"]
    assert phi.max() > 0.3 and phi[-1] == 0


def test_grains_see_the_fluid_of_the_column_at_their_height(transport_dir):
    _, s = _series(transport_dir)
    g, f = read_vtu(s.files("grains")[-1]), read_vtu(s.files("fluid")[-1])
    mobile = g.point_data["fixed"] == 0
    ug = g.point_data["fluid_velocity"][mobile, 0]
    zg = g.points[mobile, 2]
    expect = np.interp(zg, f.points[:, 2], f.point_data["u"])
    np.testing.assert_allclose(ug, expect, rtol=0.02, atol=0.02 * f.point_data["u"].max())


def test_resumed_run_lists_the_same_snapshots_at_the_same_times(runs_dir):
    a = sedrans.open_run(runs_dir / "transport").snapshots
    b = sedrans.open_run(runs_dir / "transport_resumed").snapshots
    assert [(e.time, e.name, e.file.name) for e in a.entries] == [(e.time, e.name, e.file.name) for e in b.entries]


def test_schema_reader_refuses_a_truncated_or_foreign_file(transport_dir, tmp_path):
    _, s = _series(transport_dir)
    blob = s.files("grains")[0].read_bytes()
    cut = tmp_path / "cut.vtu"
    cut.write_bytes(blob[: len(blob) // 2])
    with pytest.raises((VtkFormatError, ValueError)):
        read_vtu(cut)
    legacy = tmp_path / "legacy.vtk"
    legacy.write_text("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n")
    with pytest.raises(VtkFormatError, match="no <AppendedData>"):
        read_vtu(legacy)
    # a block size that runs past the end is caught, not read as garbage
    i = blob.index(b"<AppendedData encoding=\"raw\">\n_") + len("<AppendedData encoding=\"raw\">\n_")
    big = blob[:i] + struct.pack("<Q", 10**9) + blob[i + 8:]
    bad = tmp_path / "bad.vtu"
    bad.write_bytes(big)
    with pytest.raises(VtkFormatError, match="runs past the end"):
        read_vtu(bad)


def _vtk():
    try:
        import vtk  # Debian python3-vtk9
    except ImportError:
        pytest.skip("VTK's Python module is not installed (Debian: apt-get install python3-vtk9); "
                    "the schema-following reader above still checked the files")
    return vtk


def _vtk_read(vtk, path):
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    assert r.GetErrorCode() == 0, path
    out = r.GetOutput()
    pd = out.GetPointData()
    arrays = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    fd = out.GetFieldData().GetArray("TimeValue")
    return out, arrays, (None if fd is None else fd.GetValue(0)), vtk_to_numpy(out.GetPoints().GetData())


def test_vtk_reads_the_grain_and_fluid_files_as_written(transport_dir):
    vtk = _vtk()
    _, s = _series(transport_dir)
    for e in s.entries:
        ours = read_vtu(e.file)
        grid, arrays, t, pts = _vtk_read(vtk, e.file)
        assert grid.GetNumberOfPoints() == ours.number_of_points
        assert t == e.time
        np.testing.assert_array_equal(pts, ours.points)
        expect = GRAIN_ARRAYS if e.name == "grains" else FLUID_ARRAYS
        assert set(arrays) == set(expect), e.file
        for name in expect:
            np.testing.assert_array_equal(arrays[name], ours.point_data[name])
        if e.name == "fluid":
            assert grid.GetNumberOfCells() == 1 and grid.GetCellType(0) == vtk.VTK_POLY_LINE
        else:
            assert grid.GetNumberOfCells() == grid.GetNumberOfPoints() and grid.GetCellType(0) == vtk.VTK_VERTEX
