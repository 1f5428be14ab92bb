"""A run folder of ``sedrans run SCENE --out DIR`` as one object."""

from __future__ import annotations

import json
import tomllib
from functools import cached_property
from pathlib import Path

import pandas as pd

from .tables import read_table
from .vtk import Series, read_pvd, read_vtu


class Run:
    """The outputs of one run (docs/output.md).

    >>> run = Run("out/transport_water")
    >>> run.summary["q_sat"], run.units["q_sat"]
    >>> run.timeseries[["t", "q"]]
    >>> run.table("fluid_profile").attrs["units"]
    """

    def __init__(self, path: str | Path):
        self.path = Path(path)
        if not (self.path / "summary.json").is_file():
            raise FileNotFoundError(f"{self.path}: no summary.json (not the output folder of a sedrans run, "
                                    f"or the run stopped before writing it)")

    def __repr__(self) -> str:
        return f"Run({str(self.path)!r}, kind={self.kind!r}, tables={self.table_names})"

    # ---- summary.json -------------------------------------------------------
    @cached_property
    def _summary_json(self) -> dict:
        with (self.path / "summary.json").open() as f:
            return json.load(f)

    @property
    def summary(self) -> dict:
        """The scalars of summary.json (without its "units" entry)."""
        return {k: v for k, v in self._summary_json.items() if k != "units"}

    @property
    def units(self) -> dict[str, str]:
        """key -> unit of the numbers in summary.json."""
        return dict(self._summary_json.get("units", {}))

    @property
    def kind(self) -> str:
        return self.summary.get("kind", "")

    @property
    def complete(self) -> bool:
        """False for a transport run stopped early (resume with --resume)."""
        return bool(self.summary.get("complete", True))

    def quantity(self, key: str) -> tuple[object, str | None]:
        """(value, unit) of a summary key."""
        return self.summary[key], self.units.get(key)

    def summary_frame(self) -> pd.DataFrame:
        """The summary as a table: one row per key, with value, error and unit."""
        s, u = self.summary, self.units
        rows = [{"key": k, "value": v, "error": s.get(k + "_err"), "unit": u.get(k)}
                for k, v in s.items() if not k.endswith("_err")]
        return pd.DataFrame(rows).set_index("key")

    # ---- tables -------------------------------------------------------------
    @property
    def table_names(self) -> list[str]:
        """The stems of the run's .dat tables ("timeseries", "fluid_profile", ...)."""
        return sorted(p.stem for p in self.path.glob("*.dat"))

    def table(self, name: str) -> pd.DataFrame:
        """A table by stem, as a DataFrame with units in ``.attrs["units"]``."""
        stem = name[:-4] if name.endswith(".dat") else name
        f = self.path / f"{stem}.dat"
        if not f.is_file():
            raise KeyError(f"{self.path}: no table {stem}.dat (this run has: {', '.join(self.table_names) or 'none'})")
        return read_table(f)

    @property
    def tables(self) -> dict[str, pd.DataFrame]:
        """Every table of the run, by stem."""
        return {n: self.table(n) for n in self.table_names}

    @property
    def timeseries(self) -> pd.DataFrame:
        """timeseries.dat of a transport run; t is time since the flow started."""
        return self.table("timeseries")

    # ---- scene --------------------------------------------------------------
    @cached_property
    def scene(self) -> dict:
        """scene.resolved.toml (defaults filled in), parsed with tomllib."""
        with (self.path / "scene.resolved.toml").open("rb") as f:
            return tomllib.load(f)

    # ---- ParaView series ----------------------------------------------------
    @property
    def has_snapshots(self) -> bool:
        return (self.path / "snapshots.pvd").is_file()

    @cached_property
    def snapshots(self) -> Series:
        """snapshots.pvd (transport.vtk_interval > 0): times and files."""
        return read_pvd(self.path / "snapshots.pvd")

    def snapshot(self, index: int, part: str = "grains"):
        """Snapshot number ``index`` of ``part`` ("grains" or "fluid"), read with sedrans.vtk."""
        return read_vtu(self.snapshots.files(part)[index])


def open_run(path: str | Path) -> Run:
    """Open the output folder of a sedrans run."""
    return Run(path)
