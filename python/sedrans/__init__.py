"""Read and plot the output of sedrans runs.

    import sedrans
    run = sedrans.open_run("out/transport_water")
    run.summary["q_sat"], run.units["q_sat"]     # value and unit
    run.timeseries                                # DataFrame, t since the flow started
    run.table("fluid_profile").attrs["units"]     # name -> unit of every column
    run.scene["transport"]["theta"]               # the resolved scene
    sedrans.read_results("build/report/results.tsv")

Units are the paper's (d, sqrt(d/g), sqrt(g*d), rho_f*u_*^2); docs/output.md
lists every file and column.
"""

from .results import read_results, verdicts
from .run import Run, open_run
from .tables import TableFormatError, label, parse_columns_line, read_table, units
from .vtk import read_pvd, read_vtu

__version__ = "0.1.0"

__all__ = ["Run", "open_run", "read_table", "read_results", "verdicts", "units", "label", "parse_columns_line",
           "TableFormatError", "read_pvd", "read_vtu", "__version__"]
