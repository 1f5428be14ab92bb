"""The table header convention (docs/output.md) on real files."""

import math

import numpy as np
import pytest

import sedrans
from sedrans.tables import TableFormatError, parse_columns_line

RUN_KINDS = ["transport", "smooth_wall", "static_bed", "settling"]


def test_every_table_of_every_run_kind_has_unique_named_columns_with_units(runs_dir):
    seen = 0
    for kind in RUN_KINDS:
        for f in sorted((runs_dir / kind).glob("*.dat")):
            df = sedrans.read_table(f)
            u = df.attrs["units"]
            assert list(u) == list(df.columns), f
            assert len(set(df.columns)) == len(df.columns), f
            assert all(u[c] for c in df.columns), f
            assert len(df) > 0, f
            assert np.isfinite(df.to_numpy()).all(), f
            seen += 1
    assert seen >= 7


def test_fluid_profile_has_both_velocities_under_distinct_names(transport_dir):
    run = sedrans.open_run(transport_dir)
    fp = run.table("fluid_profile")
    assert fp.attrs["units"]["u"] == "u_*"
    assert fp.attrs["units"]["u_dem"] == "sqrt(g*d)"
    # u_dem = u u_*: the same velocity in the two units
    np.testing.assert_allclose(fp["u_dem"], fp["u"] * run.summary["u_star"], rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(fp["tau_total"], fp["tau_f"] + fp["tau_p"], rtol=1e-12, atol=1e-15)


def test_flux_density_is_not_named_like_the_shields_number(transport_dir):
    tp = sedrans.open_run(transport_dir).table("transport_profile")
    assert "vartheta" in tp.columns and "theta" not in tp.columns
    assert tp.attrs["units"]["vartheta"] == "sqrt(g*d)"


def test_flux_density_integrates_to_the_profile_flux(transport_dir):
    # q_sat_profile: the integral of vartheta above the bed surface z = 0
    run = sedrans.open_run(transport_dir)
    tp = run.table("transport_profile")
    above = tp[tp["z"] > 0]
    q = float(np.sum(above["vartheta"]) * (tp["z"].iloc[1] - tp["z"].iloc[0]))
    assert math.isclose(q, run.summary["q_sat_profile"], rel_tol=0.05, abs_tol=1e-3)


def test_parameter_line_names_the_box_and_its_area(transport_dir):
    tp = sedrans.read_table(transport_dir / "timeseries.dat")
    line = " ".join(tp.attrs["comments"])
    assert "box length L = 20 d" in line and "area L W = " in line


def test_blessed_and_stored_tables_follow_the_convention(repo):
    files = sorted((repo / "data" / "blessed").glob("*.dat")) + [repo / "data" / "bed_profile_quasi2d.dat"]
    assert len(files) >= 11
    for f in files:
        df = sedrans.read_table(f)
        assert len(df.columns) >= 2 and len(df) > 0, f


def test_columns_line_rejects_repeated_names_and_tokens_without_unit(tmp_path):
    with pytest.raises(TableFormatError, match="repeated: u"):
        parse_columns_line("# columns: z[d] u[u_*] u[sqrt(g*d)]")
    with pytest.raises(TableFormatError, match="not name\\[unit\\]"):
        parse_columns_line("# columns: z[d] u")
    f = tmp_path / "old.dat"
    f.write_text("# title\n# [1]z [d] [2]u [u*]\n0 1\n")
    with pytest.raises(TableFormatError, match="no '# columns:' line"):
        sedrans.read_table(f)
    f.write_text("# title\n# columns: z[d] u[u_*]\n0 1 2\n")
    with pytest.raises(TableFormatError, match="row 1 has 3 values for 2 columns"):
        sedrans.read_table(f)
