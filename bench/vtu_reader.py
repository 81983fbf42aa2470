"""Read the deal.II VTU files shism writes (zlib-compressed, base64
binary): points, quad cells and point/cell fields as numpy arrays."""
import base64
import re
import struct
import zlib

import numpy as np

_TYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32,
          "UInt8": np.uint8, "Int64": np.int64, "UInt32": np.uint32}


def _decode(text, dtype):
    text = text.strip()
    # header: [blocks, block size, last block size, compressed sizes...]
    first = base64.b64decode(text[:24])
    n_blocks = struct.unpack("<I", first[:4])[0]
    header_chars = 4 * ((4 * (3 + n_blocks) + 2) // 3)
    header = base64.b64decode(text[:header_chars])
    sizes = struct.unpack(f"<{3 + n_blocks}I", header)[3:]
    data = base64.b64decode(text[header_chars:])
    out, pos = b"", 0
    for s in sizes:
        out += zlib.decompress(data[pos:pos + s])
        pos += s
    return np.frombuffer(out, dtype=dtype)


def read(path):
    """{'points': (n, 3), 'cells': (m, 4) point indices in VTK quad order,
    name: array} for every DataArray."""
    text = open(path).read()
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)"(?: Name="(\w+)")?(?: NumberOfComponents="(\d+)")?'
                         r'[^>]*format="binary">(.*?)</DataArray>', text, re.S):
        dtype, name, comps, body = m.groups()
        a = _decode(body, _TYPES[dtype])
        if comps:
            a = a.reshape(-1, int(comps))
        arrays[name or "points"] = a
    arrays["cells"] = arrays["connectivity"].reshape(-1, 4)
    return arrays
