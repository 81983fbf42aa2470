"""Read the deal.II VTU files shism writes (zlib-compressed, base64
binary): points, quad cells and point/cell fields, as flat Python arrays
(read_flat, no numpy: the tests use it) or numpy arrays (read)."""
import array
import base64
import re
import struct
import zlib

# VTK type: array typecode (standard sizes)
_TYPES = {"Float32": "f", "Float64": "d", "Int32": "i", "UInt8": "B", "Int64": "q",
          "UInt32": "I"}


def _decode(text, typecode):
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
    return array.array(typecode, out)


def read_flat(path):
    """{name: (flat array, components)} for every DataArray ('points' for
    the points' coordinates)."""
    text = open(path).read()
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)"(?: Name="(\w+)")?(?: NumberOfComponents="(\d+)")?'
                         r'[^>]*format="binary">(.*?)</DataArray>', text, re.S):
        vtk_type, name, comps, body = m.groups()
        arrays[name or "points"] = (_decode(body, _TYPES[vtk_type]), int(comps or 1))
    return arrays


def read(path):
    """{'points': (n, 3), 'cells': (m, 4) point indices in VTK quad order,
    name: array} for every DataArray."""
    import numpy as np
    arrays = {}
    for name, (flat, comps) in read_flat(path).items():
        a = np.asarray(flat)
        arrays[name] = a.reshape(-1, comps) if comps > 1 else a
    arrays["cells"] = arrays["connectivity"].reshape(-1, 4)
    return arrays
