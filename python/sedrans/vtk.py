"""A reader of the ParaView files of a run, written to the VTK XML schema.

sedrans writes ``snapshots.pvd`` (a ``Collection``) and, per snapshot,
``vtk/grains_NNNNN.vtu`` and ``vtk/fluid_NNNNN.vtu`` (``UnstructuredGrid``
with ``format="appended"`` arrays in an ``<AppendedData encoding="raw">``
section: each block is a size header of type ``header_type`` followed by
the values, in ``byte_order``). This module reads exactly that part of the
schema with numpy alone, so a run can be inspected without VTK; ParaView and
VTK's ``vtkXMLUnstructuredGridReader`` read the same files.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

_TYPES = {
    "Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2", "Int32": "i4", "UInt32": "u4",
    "Int64": "i8", "UInt64": "u8", "Float32": "f4", "Float64": "f8",
}


class VtkFormatError(ValueError):
    """A file outside the part of the VTK XML schema this reader follows."""


@dataclass
class UnstructuredGrid:
    points: np.ndarray                      # (n, 3)
    point_data: dict[str, np.ndarray]       # name -> (n,) or (n, components)
    field_data: dict[str, np.ndarray]
    connectivity: np.ndarray
    offsets: np.ndarray
    types: np.ndarray                       # VTK cell types (1 vertex, 4 poly-line)
    path: str = ""

    @property
    def time(self) -> float | None:
        t = self.field_data.get("TimeValue")
        return None if t is None else float(np.ravel(t)[0])

    @property
    def number_of_points(self) -> int:
        return int(self.points.shape[0])


@dataclass
class SeriesEntry:
    time: float
    part: int
    name: str
    file: Path


@dataclass
class Series:
    """A ``.pvd`` collection: its data sets in file order."""
    path: Path
    entries: list[SeriesEntry] = field(default_factory=list)

    def times(self, name: str | None = None) -> list[float]:
        """The distinct times (of the data sets called ``name`` if given)."""
        ts = sorted({e.time for e in self.entries if name is None or e.name == name})
        return ts

    def files(self, name: str) -> list[Path]:
        return [e.file for e in self.entries if e.name == name]


def read_pvd(path: str | Path) -> Series:
    path = Path(path)
    root = ET.parse(path).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise VtkFormatError(f"{path}: not a VTKFile of type Collection")
    coll = root.find("Collection")
    if coll is None:
        raise VtkFormatError(f"{path}: no <Collection>")
    s = Series(path)
    for ds in coll.findall("DataSet"):
        try:
            s.entries.append(SeriesEntry(float(ds.get("timestep")), int(ds.get("part", "0")), ds.get("name", ""),
                                         path.parent / ds.get("file")))
        except (TypeError, ValueError) as e:
            raise VtkFormatError(f"{path}: DataSet {ds.attrib}: {e}") from None
    return s


def _arrays(parent, read) -> dict[str, np.ndarray]:
    out = {}
    if parent is None:
        return out
    for da in parent.findall("DataArray"):
        out[da.get("Name")] = read(da)
    return out


def read_vtu(path: str | Path) -> UnstructuredGrid:
    path = Path(path)
    blob = path.read_bytes()
    tag = blob.find(b"<AppendedData")
    if tag < 0:
        raise VtkFormatError(f"{path}: no <AppendedData> section")
    gt = blob.find(b">", tag)
    start = blob.find(b"_", gt)  # the data begin after the underscore
    if gt < 0 or start < 0:
        raise VtkFormatError(f"{path}: malformed <AppendedData> tag")
    head = blob[tag:gt + 1].decode()
    if 'encoding="raw"' not in head:
        raise VtkFormatError(f"{path}: appended data are not raw ({head})")
    root = ET.fromstring(blob[:tag] + b"</VTKFile>")
    if root.tag != "VTKFile" or root.get("type") != "UnstructuredGrid":
        raise VtkFormatError(f"{path}: not a VTKFile of type UnstructuredGrid")
    order = {"LittleEndian": "<", "BigEndian": ">"}.get(root.get("byte_order", "LittleEndian"))
    htype = _TYPES.get(root.get("header_type", "UInt32"))
    if order is None or htype not in ("u4", "u8"):
        raise VtkFormatError(f"{path}: byte_order {root.get('byte_order')!r} / header_type {root.get('header_type')!r}")
    hsize = np.dtype(htype).itemsize
    data0 = start + 1

    def read(da) -> np.ndarray:
        if da.get("format") != "appended":
            raise VtkFormatError(f"{path}: DataArray {da.get('Name')!r} format {da.get('format')!r} (expected appended)")
        t = _TYPES.get(da.get("type"))
        if t is None:
            raise VtkFormatError(f"{path}: DataArray {da.get('Name')!r} of type {da.get('type')!r}")
        at = data0 + int(da.get("offset"))
        nbytes = int(np.frombuffer(blob, dtype=order + htype, count=1, offset=at)[0])
        if at + hsize + nbytes > len(blob):
            raise VtkFormatError(f"{path}: DataArray {da.get('Name')!r} runs past the end of the file")
        dt = np.dtype(order + t)
        if nbytes % dt.itemsize:
            raise VtkFormatError(f"{path}: DataArray {da.get('Name')!r}: {nbytes} bytes is not a whole number of {t}")
        a = np.frombuffer(blob, dtype=dt, count=nbytes // dt.itemsize, offset=at + hsize).copy()
        comps = int(da.get("NumberOfComponents", "1"))
        return a.reshape(-1, comps) if comps > 1 else a

    grid = root.find("UnstructuredGrid")
    piece = grid.find("Piece") if grid is not None else None
    if piece is None:
        raise VtkFormatError(f"{path}: no <UnstructuredGrid><Piece>")
    n = int(piece.get("NumberOfPoints"))
    ncells = int(piece.get("NumberOfCells"))
    pts = piece.find("Points/DataArray")
    if pts is None:
        raise VtkFormatError(f"{path}: no <Points>")
    points = read(pts).reshape(-1, 3)
    cells = _arrays(piece.find("Cells"), read)
    for k in ("connectivity", "offsets", "types"):
        if k not in cells:
            raise VtkFormatError(f"{path}: <Cells> has no {k} array")
    pd_ = _arrays(piece.find("PointData"), read)
    if points.shape[0] != n:
        raise VtkFormatError(f"{path}: {points.shape[0]} points, NumberOfPoints = {n}")
    for name, a in pd_.items():
        if a.shape[0] != n:
            raise VtkFormatError(f"{path}: point array {name!r} has {a.shape[0]} tuples for {n} points")
    if len(cells["types"]) != ncells or len(cells["offsets"]) != ncells:
        raise VtkFormatError(f"{path}: {len(cells['types'])} cell types for NumberOfCells = {ncells}")
    return UnstructuredGrid(points, pd_, _arrays(grid.find("FieldData"), read), cells["connectivity"],
                            cells["offsets"], cells["types"], str(path))
