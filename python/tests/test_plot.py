"""matplotlib figures of a run (Agg backend)."""

import matplotlib

matplotlib.use("Agg")

import numpy as np

import sedrans
from sedrans import plot


def test_plot_run_writes_profiles_timeseries_and_flux_convergence(transport_dir, tmp_path):
    files = plot.plot_run(transport_dir, tmp_path)
    assert [f.name for f in files] == ["profiles.png", "timeseries.png", "flux_convergence.png"]
    for f in files:
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f.stat().st_size > 10000


def test_flux_convergence_ends_at_the_steady_mean_flux(transport_dir):
    run = sedrans.open_run(transport_dir)
    t, mean = plot.flux_convergence(run)
    assert t[0] >= run.summary["t_steady"] - 1e-9
    ts = run.timeseries
    assert np.isclose(mean[-1], ts[ts["t"] >= run.summary["t_steady"]]["q"].mean())


def test_other_kinds_plot_their_profile(runs_dir, tmp_path):
    expect = {"smooth_wall": ["profiles.png"], "static_bed": ["profiles.png"], "settling": ["timeseries.png"]}
    for kind, names in expect.items():
        files = plot.plot_run(runs_dir / kind, tmp_path / kind)
        assert [f.name for f in files] == names, kind
