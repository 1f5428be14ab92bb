"""The validation report's merged table ``build/report/results.tsv``.

One row per claim of a validation driver (make validate), tab-separated:
driver, claim, metric, value, error_bar, reference, reference_source,
paper_value, rel_error, tolerance, verdict (PASS, FAIL, UNRESOLVED,
DIFFERS or INFO: validation/README.md, "How to read a verdict"),
run_time_s, note (newer tables add margin_se and explanation). Empty cells
are "no value".
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

RESULT_COLUMNS = ["driver", "claim", "metric", "value", "error_bar", "reference", "reference_source", "paper_value",
                  "rel_error", "tolerance", "verdict", "run_time_s", "note"]
VERDICTS = ["PASS", "FAIL", "UNRESOLVED", "DIFFERS", "INFO"]
NUMERIC = ["value", "error_bar", "reference", "paper_value", "rel_error", "tolerance", "run_time_s"]


def read_results(path: str | Path = "build/report/results.tsv") -> pd.DataFrame:
    """results.tsv as a DataFrame (numbers as floats, NaN where empty)."""
    path = Path(path)
    if path.is_dir():
        path = path / "results.tsv"
    df = pd.read_csv(path, sep="\t", dtype=str, keep_default_na=False, quoting=3)
    missing = [c for c in RESULT_COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{path}: not a sedrans results table (columns missing: {', '.join(missing)})")
    for c in NUMERIC:
        df[c] = pd.to_numeric(df[c], errors="coerce")  # "" -> NaN
    df.attrs["path"] = str(path)
    return df


def verdicts(df: pd.DataFrame) -> pd.Series:
    """How many claims PASS, FAIL, are UNRESOLVED (within one error bar of their bound), DIFFERS and INFO."""
    return df["verdict"].value_counts().reindex(VERDICTS, fill_value=0)
