"""The ``.dat`` tables of sedrans (header convention of docs/output.md).

A table is ``#`` comment lines, one of which names the columns::

    # <title>
    # <comment> ...
    # columns: z[d] u[u_*] u_dem[sqrt(g*d)] ...
    0 0.5 0.7 ...

Each column token is ``name[unit]``: an identifier, unique in the table, and
the unit without blanks (``-`` for a pure number). The rows are
whitespace-separated numbers.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

COLUMNS_PREFIX = "columns:"
_TOKEN = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\[([^\[\]\s#]+)\]$")


class TableFormatError(ValueError):
    """A file that does not follow the table header convention."""


def parse_columns_line(line: str) -> list[tuple[str, str]]:
    """The (name, unit) pairs of a ``# columns:`` line."""
    text = line.lstrip("#").strip()
    if not text.startswith(COLUMNS_PREFIX):
        raise TableFormatError(f"not a columns line: {line!r}")
    pairs = []
    for token in text[len(COLUMNS_PREFIX):].split():
        m = _TOKEN.match(token)
        if not m:
            raise TableFormatError(f"column token {token!r} is not name[unit]")
        pairs.append((m.group(1), m.group(2)))
    names = [n for n, _ in pairs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise TableFormatError(f"column names repeated: {', '.join(dup)}")
    return pairs


def read_table(path: str | Path) -> pd.DataFrame:
    """Read a sedrans table into a DataFrame.

    The columns carry the names of the header; ``df.attrs`` holds ``units``
    (name -> unit), ``title``, ``comments`` (the other ``#`` lines) and
    ``path``.
    """
    path = Path(path)
    title = None
    comments: list[str] = []
    columns: list[tuple[str, str]] | None = None
    rows: list[list[float]] = []
    with path.open() as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line:
                continue
            if line.startswith("#"):
                body = line[1:].strip()
                if body.startswith(COLUMNS_PREFIX):
                    try:
                        columns = parse_columns_line(line)
                    except TableFormatError as e:
                        raise TableFormatError(f"{path}:{lineno}: {e}") from None
                elif title is None:
                    title = body
                else:
                    comments.append(body)
                continue
            try:
                rows.append([float(x) for x in line.split()])
            except ValueError:
                raise TableFormatError(f"{path}:{lineno}: not a row of numbers: {line!r}") from None
    if columns is None:
        raise TableFormatError(f"{path}: no '# columns:' line (not a sedrans table, or written before the convention)")
    names = [n for n, _ in columns]
    for i, r in enumerate(rows):
        if len(r) != len(names):
            raise TableFormatError(f"{path}: row {i + 1} has {len(r)} values for {len(names)} columns")
    data = np.array(rows, dtype=float).reshape(len(rows), len(names))
    df = pd.DataFrame(data, columns=names)
    df.attrs["units"] = dict(columns)
    df.attrs["title"] = title or ""
    df.attrs["comments"] = comments
    df.attrs["path"] = str(path)
    return df


def units(df: pd.DataFrame) -> dict[str, str]:
    """name -> unit of a table read by :func:`read_table`."""
    return dict(df.attrs.get("units", {}))


def label(df: pd.DataFrame, column: str) -> str:
    """An axis label ``column [unit]``."""
    u = df.attrs.get("units", {}).get(column)
    return f"{column} [{u}]" if u else column
