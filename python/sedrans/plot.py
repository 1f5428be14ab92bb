"""matplotlib figures of a run: profiles, time series, flux convergence.

Every function takes a :class:`sedrans.Run` and returns the matplotlib
Figure; ``plot_run`` writes them all as PNG files. The backend is left to
the caller (``matplotlib.use("Agg")`` for files without a display).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .run import Run
from .tables import label


def _plt():
    import matplotlib.pyplot as plt  # imported here: reading runs needs no matplotlib
    return plt


def plot_profiles(run: Run):
    """Transport run: phi/phi_b, flux density, fluid velocity and stresses
    against z. Other kinds: the columns of profile.dat against z."""
    plt = _plt()
    if "transport_profile" in run.table_names:
        tp, fp = run.table("transport_profile"), run.table("fluid_profile")
        fp = fp[fp["z"] <= 20.0]  # the transport layer and the flow just above it
        fig, ax = plt.subplots(1, 4, figsize=(14, 4.5), sharey=True)
        ax[0].plot(tp["phi_over_phi_b"], tp["z"], "k-")
        ax[0].set_xlabel(label(tp, "phi_over_phi_b"))
        ax[1].plot(tp["vartheta"], tp["z"], "r-")
        ax[1].set_xlabel("flux density " + label(tp, "vartheta"))
        ax[2].plot(fp["u"], fp["z"], "b-")
        ax[2].set_xlabel("fluid " + label(fp, "u"))
        for c, style in (("tau_f", "b-"), ("tau_p", "r-"), ("tau_total", "k--")):
            ax[3].plot(fp[c], fp["z"], style, label=c)
        ax[3].set_xlabel(f"stress [{fp.attrs['units']['tau_f']}]")
        ax[3].legend()
        ax[0].set_ylabel(label(tp, "z") + ", 0 where phi = phi_b/2")
        ax[0].set_ylim(float(tp["z"].min()), float(fp["z"].max()))
    else:
        pr = run.table("profile")
        cols = [c for c in pr.columns if c != "z"]
        fig, ax = plt.subplots(1, len(cols), figsize=(3 * len(cols), 4.5), sharey=True)
        for a, c in zip(np.atleast_1d(ax), cols):
            a.plot(pr[c], pr["z"], "b-")
            a.set_xlabel(label(pr, c))
        np.atleast_1d(ax)[0].set_ylabel(label(pr, "z"))
        if (pr["z"] > 0).all():
            np.atleast_1d(ax)[0].set_yscale("log")
    for a in np.atleast_1d(ax):
        a.grid(True, alpha=0.3)
    fig.suptitle(f"{run.path.name}: profiles ({run.kind})")
    fig.tight_layout()
    return fig


def plot_timeseries(run: Run):
    """timeseries.dat: q, n, u_bar and u(1 d) against t (t_steady marked);
    a settling run: settling.dat."""
    plt = _plt()
    if "timeseries" not in run.table_names:
        if "settling" not in run.table_names:
            raise KeyError(f"{run.path}: no timeseries.dat or settling.dat (a {run.kind} run has no time series)")
        t = run.table("settling")
        fig, ax = plt.subplots(figsize=(7, 4.5))
        x = t.columns[0]
        for c in t.columns[1:]:
            ax.plot(t[x], t[c], label=label(t, c))
        ax.set_xlabel(label(t, x))
        ax.legend()
        ax.grid(True, alpha=0.3)
        fig.suptitle(f"{run.path.name}: {t.attrs['title']}")
        return fig
    ts = run.timeseries
    cols = ["q", "n", "u_bar", "u_1d"]
    fig, ax = plt.subplots(len(cols), 1, figsize=(8, 8), sharex=True)
    t_ss = run.summary.get("t_steady")
    for a, c in zip(ax, cols):
        a.plot(ts["t"], ts[c], "b-", lw=0.8)
        a.set_ylabel(label(ts, c))
        if isinstance(t_ss, (int, float)):
            a.axvline(t_ss, color="gray", ls="--", lw=1)
        a.grid(True, alpha=0.3)
    ax[-1].set_xlabel(label(ts, "t") + ", since the flow started")
    fig.suptitle(f"{run.path.name}: time series (dashed: t_steady)")
    fig.tight_layout()
    return fig


def flux_convergence(run: Run):
    """(t, running mean of q from t_steady) of a transport run: the average
    q_sat is taken over, as it converges."""
    ts = run.timeseries
    t_ss = run.summary.get("t_steady") or 0.0
    sel = ts[ts["t"] >= t_ss]
    q = sel["q"].to_numpy()
    return sel["t"].to_numpy(), np.cumsum(q) / np.arange(1, len(q) + 1)


def plot_flux_convergence(run: Run):
    """q(t), its running mean from t_steady and q_sat with its error bar."""
    plt = _plt()
    ts = run.timeseries
    t, mean = flux_convergence(run)
    s, u = run.summary, run.units
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(ts["t"], ts["q"], color="lightsteelblue", lw=0.8, label="q(t)")
    ax.plot(t, mean, "b-", lw=1.5, label="running mean from t_steady")
    q_sat, err = s.get("q_sat"), s.get("q_sat_err")
    if isinstance(q_sat, (int, float)):
        ax.axhline(q_sat, color="k", lw=1, label=f"q_sat = {q_sat:.4g}" + (f" +- {err:.2g}" if err else ""))
        if isinstance(err, (int, float)):
            ax.axhspan(q_sat - err, q_sat + err, color="gray", alpha=0.25)
    ax.set_xlabel(label(ts, "t"))
    ax.set_ylabel(f"q [{u.get('q_sat', ts.attrs['units']['q'])}]")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.suptitle(f"{run.path.name}: flux convergence")
    fig.tight_layout()
    return fig


def plot_run(run: Run | str | Path, out: str | Path | None = None) -> list[Path]:
    """Write the run's figures as PNG into ``out`` (default DIR/plots_py);
    returns the files written."""
    run = run if isinstance(run, Run) else Run(run)
    out = Path(out) if out is not None else run.path / "plots_py"
    out.mkdir(parents=True, exist_ok=True)
    plt = _plt()
    names = set(run.table_names)
    figs = {}
    if names & {"transport_profile", "profile"}:
        figs["profiles"] = plot_profiles(run)
    if names & {"timeseries", "settling"}:
        figs["timeseries"] = plot_timeseries(run)
    if "timeseries" in names:
        figs["flux_convergence"] = plot_flux_convergence(run)
    written = []
    for name, fig in figs.items():
        f = out / f"{name}.png"
        fig.savefig(f, dpi=100)
        plt.close(fig)
        written.append(f)
    return written
