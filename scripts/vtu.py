"""Reader of the VTU snapshots and PVD collections ryushi writes (numpy only).

A snapshot is a VTK XML UnstructuredGrid whose arrays lie in one appended raw block:
the XML header is parsed with xml.etree up to the <AppendedData> marker, then each
DataArray is read at base + offset as a UInt64 byte count followed by the raw values.
Ascii arrays (the TIME field data) are read from their text.

    snap = read_vtu("out/dam/snapshots/dam_000010.vtu")
    snap.points          # (N, 3) float64, z = 0 in 2D
    snap.point_data      # {"kind": (N,), "velocity": (N, 3), ...}
    snap.time            # simulated time, s (None if the file has no TIME)
    read_pvd("out/dam/dam.pvd")   # [(time, Path), ...] in file order
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

DTYPES = {
    "Float64": "f8", "Float32": "f4",
    "Int64": "i8", "Int32": "i4", "Int16": "i2", "Int8": "i1",
    "UInt64": "u8", "UInt32": "u4", "UInt16": "u2", "UInt8": "u1",
}

MARKER = b'<AppendedData encoding="raw">'


class VtuError(Exception):
    """A file that is not a VTU/PVD this reader understands; the message names the file."""


@dataclass
class Snapshot:
    path: Path
    points: np.ndarray
    point_data: dict = field(default_factory=dict)
    field_data: dict = field(default_factory=dict)

    @property
    def time(self):
        t = self.field_data.get("TIME")
        return None if t is None or t.size == 0 else float(t.ravel()[0])

    @property
    def is_2d(self) -> bool:
        return self.points.shape[0] == 0 or not np.any(self.points[:, 2])


def _read_array(path, element, data, base, order, header_dtype):
    name = element.get("Name", "?")
    vtk_type = element.get("type")
    if vtk_type not in DTYPES:
        raise VtuError(f"{path}: array '{name}' has unsupported type {vtk_type!r}")
    dtype = np.dtype(DTYPES[vtk_type]).newbyteorder(order)
    components = int(element.get("NumberOfComponents", "1"))
    fmt = element.get("format", "ascii")
    if fmt == "ascii":
        values = np.array((element.text or "").split(), dtype=float).astype(dtype)
    elif fmt == "appended":
        if base is None:
            raise VtuError(f"{path}: array '{name}' is appended but the file has no raw appended data")
        start = base + int(element.get("offset"))
        header_size = header_dtype.itemsize
        if start + header_size > len(data):
            raise VtuError(f"{path}: array '{name}' lies past the end of the file (truncated?)")
        nbytes = int(np.frombuffer(data, dtype=header_dtype, count=1, offset=start)[0])
        if start + header_size + nbytes > len(data) or nbytes % dtype.itemsize:
            raise VtuError(f"{path}: array '{name}' is truncated or has a bad byte count")
        values = np.frombuffer(data, dtype=dtype, count=nbytes // dtype.itemsize, offset=start + header_size)
    else:
        raise VtuError(f"{path}: array '{name}' has format {fmt!r} (only raw appended and ascii are read)")
    if components > 1:
        if values.size % components:
            raise VtuError(f"{path}: array '{name}' size is not a multiple of {components}")
        values = values.reshape(-1, components)
    return name, values


def read_vtu(path) -> Snapshot:
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as e:
        raise VtuError(f"{path}: cannot read: {e.strerror}") from None
    cut = data.find(MARKER)
    header = data if cut < 0 else data[:cut] + b"</VTKFile>"
    try:
        root = ET.fromstring(header)
    except ET.ParseError as e:
        raise VtuError(f"{path}: not a VTU file (bad XML header: {e})") from None
    if root.tag != "VTKFile" or root.get("type") != "UnstructuredGrid":
        raise VtuError(f"{path}: not a VTU file (expected <VTKFile type=\"UnstructuredGrid\">)")
    order = "<" if root.get("byte_order", "LittleEndian") == "LittleEndian" else ">"
    header_dtype = np.dtype(DTYPES[root.get("header_type", "UInt32")]).newbyteorder(order)
    base = None
    if cut >= 0:
        underscore = data.find(b"_", cut + len(MARKER))
        if underscore < 0:
            raise VtuError(f"{path}: appended data has no '_' marker")
        base = underscore + 1
    read = lambda e: _read_array(path, e, data, base, order, header_dtype)  # noqa: E731

    piece = root.find("UnstructuredGrid/Piece")
    if piece is None:
        raise VtuError(f"{path}: no <Piece>")
    n = int(piece.get("NumberOfPoints", "0"))
    points_element = piece.find("Points/DataArray")
    if points_element is None:
        raise VtuError(f"{path}: no <Points>")
    points = read(points_element)[1].reshape(-1, 3).astype(float)
    if points.shape[0] != n:
        raise VtuError(f"{path}: {points.shape[0]} points but NumberOfPoints is {n}")
    snap = Snapshot(path=path, points=points)
    for element in piece.findall("PointData/DataArray"):
        name, values = read(element)
        if values.shape[0] != n:
            raise VtuError(f"{path}: array '{name}' has {values.shape[0]} tuples for {n} points")
        snap.point_data[name] = values
    for element in root.findall("UnstructuredGrid/FieldData/DataArray"):
        name, values = read(element)
        snap.field_data[name] = values
    return snap


def read_pvd(path):
    """[(time, path of the VTU), ...] of a PVD collection, in file order."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except OSError as e:
        raise VtuError(f"{path}: cannot read: {e.strerror}") from None
    except ET.ParseError as e:
        raise VtuError(f"{path}: not a PVD file (bad XML: {e})") from None
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise VtuError(f"{path}: not a PVD file (expected <VTKFile type=\"Collection\">)")
    out = []
    for ds in root.findall("Collection/DataSet"):
        out.append((float(ds.get("timestep", "0")), path.parent / ds.get("file", "")))
    return out
