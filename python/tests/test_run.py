"""A run folder as an object: summary with units, tables, scene."""

import math

import numpy as np

import sedrans


def test_summary_gives_every_number_a_unit(runs_dir):
    for kind in ["transport", "smooth_wall", "static_bed", "settling"]:
        run = sedrans.open_run(runs_dir / kind)
        numeric = [k for k, v in run.summary.items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        assert numeric, kind
        missing = [k for k in numeric if k not in run.units]
        assert not missing, f"{kind}: summary keys without a unit: {missing}"


def test_summary_records_program_commit_scene_hash_start_time_and_cpu(transport_dir):
    s = sedrans.open_run(transport_dir).summary
    assert s["sedrans_version"] == sedrans.__version__
    assert s["git_commit"] and s["git_commit"] != ""
    assert len(s["scene_hash"]) == 16 and int(s["scene_hash"], 16) >= 0
    assert s["start_time_utc"].endswith("Z") and s["start_time_utc"][4] == "-"
    assert s["cpu_model"] and s["compiler"]


def test_units_of_the_main_results(transport_dir):
    run = sedrans.open_run(transport_dir)
    assert run.quantity("q_sat")[1] == "d*sqrt(g*d)"
    assert run.units["q_sat_err"] == run.units["q_sat"]
    assert run.units["lambda"] == "d"
    assert run.units["run_time_s"] == "s"
    sf = run.summary_frame()
    assert sf.loc["q_sat", "unit"] == "d*sqrt(g*d)"
    assert math.isclose(sf.loc["q_sat", "error"], run.summary["q_sat_err"])


def test_timeseries_starts_when_the_flow_starts(transport_dir):
    run = sedrans.open_run(transport_dir)
    ts = run.timeseries
    dt = run.scene["transport"]["sample_interval"]
    # the first sample one sample interval (rounded to whole DEM steps) after t = 0
    assert 0 < ts["t"].iloc[0] < 1.5 * dt
    assert math.isclose(ts["t"].iloc[-1], run.scene["transport"]["duration"], rel_tol=0.02)
    assert (np.diff(ts["t"]) > 0).all()
    assert ts.attrs["units"]["t"] == "sqrt(d/g)"


def test_scene_is_the_resolved_toml(transport_dir):
    run = sedrans.open_run(transport_dir)
    assert run.scene["grains"]["count"] == 150
    assert run.scene["transport"]["theta"] == run.summary["theta"]
    assert run.kind == "transport" and run.complete


def test_table_by_name_lists_the_alternatives_when_missing(transport_dir):
    run = sedrans.open_run(transport_dir)
    assert {"timeseries", "transport_profile", "fluid_profile", "exchange"} <= set(run.table_names)
    try:
        run.table("nope")
    except KeyError as e:
        assert "timeseries" in str(e)
    else:
        raise AssertionError("no KeyError")


def test_results_tsv_of_the_report_reads_with_numbers_and_verdicts(repo, tmp_path):
    f = repo / "data" / "full_tier" / "report" / "transport_air" / "results.tsv"
    df = sedrans.read_results(f)
    assert len(df) > 0
    assert df["value"].dtype.kind == "f"
    assert set(df["verdict"]) <= set(sedrans.results.VERDICTS)
    assert sedrans.verdicts(df).sum() == len(df)
    # empty cells are "no value"
    bad = tmp_path / "results.tsv"
    bad.write_text("driver\tclaim\n")
    try:
        sedrans.read_results(bad)
    except ValueError as e:
        assert "columns missing" in str(e)
    else:
        raise AssertionError("accepted a table without the results columns")
