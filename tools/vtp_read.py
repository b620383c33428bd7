"""Reads froude's .vtp snapshots (appended raw binary) into numpy arrays: read_vtp(path) -> dict."""
import re
import numpy as np

_TYPES = {"Float32": np.float32, "Float64": np.float64, "UInt8": np.uint8, "UInt32": np.uint32}


def read_vtp(path):
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData encoding=\"raw\">") + len(b"<AppendedData encoding=\"raw\">")
    start = raw.index(b"_", start) + 1
    header = raw[:start].decode("ascii", "replace")
    out = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)"(?: NumberOfComponents="(\d+)")? format="appended" offset="(\d+)"', header):
        dtype, name, comps, off = _TYPES[m.group(1)], m.group(2), int(m.group(3) or 1), int(m.group(4))
        nbytes = int(np.frombuffer(raw, np.uint32, 1, start + off)[0])
        arr = np.frombuffer(raw, dtype, nbytes // np.dtype(dtype).itemsize, start + off + 4)
        out[name] = arr.reshape(-1, comps) if comps > 1 else arr
    return out
