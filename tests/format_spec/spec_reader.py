"""A .spax reader that uses only what docs/format.md states, with Debian's python3-zstandard and
numpy: if the spec is wrong or leaves something out, this reader disagrees with spax.

read_spax(path) -> (manifest XML root, {map name: numpy array of shape (height, width, channels)})
"""
import hashlib
import struct
import xml.etree.ElementTree as ET

import numpy as np
import zstandard

MAGIC = b"\x89SPAX\r\n\x1a"
DTYPES = {"f32": "<f4", "f16": "<f2", "u8": "u1", "u16": "<u2", "u32": "<u4"}


def _chunk(data, table_offset, index):
    entry = data[table_offset + 64 * index: table_offset + 64 * (index + 1)]
    offset, stored, raw = struct.unpack_from("<QQQ", entry, 0)
    codec, filt, element = entry[24], entry[25], entry[26]
    assert entry[27:32] == b"\0" * 5, f"chunk {index}: reserved bytes are not zero"
    payload = data[offset: offset + stored]
    assert len(payload) == stored, f"chunk {index}: runs past the end of the file"
    assert hashlib.sha256(payload).digest() == entry[32:64], f"chunk {index}: SHA-256 of the stored bytes"
    if codec == 1:
        payload = zstandard.ZstdDecompressor().decompress(payload, max_output_size=raw)
    else:
        assert codec == 0, f"chunk {index}: codec {codec}"
    assert len(payload) == raw, f"chunk {index}: raw size"
    if filt == 1:  # byte 0 of every element, then byte 1 of every element, ...
        payload = np.frombuffer(payload, np.uint8).reshape(element, raw // element).T.tobytes()
    else:
        assert filt == 0, f"chunk {index}: filter {filt}"
    return payload


def read_spax(path):
    data = open(path, "rb").read()
    assert data[:8] == MAGIC, "magic"
    major, minor, flags, m_off, m_size, t_off, count = struct.unpack_from("<HHIQQQQ", data, 8)
    assert major == 1, f"major version {major}"
    manifest = data[m_off: m_off + m_size]
    table = data[t_off: t_off + 64 * count]
    assert hashlib.sha256(manifest).digest()[:8] == data[48:56], "manifest hash"
    assert hashlib.sha256(data[:56] + table).digest()[:8] == data[56:64], "header and table hash"
    root = ET.fromstring(manifest)
    maps = {}
    for m in root.iter("map"):
        width, height, channels, tile = (int(m.get(k)) for k in ("width", "height", "channels", "tile"))
        dtype = np.dtype(DTYPES[m.get("dtype")])
        out = np.zeros((height, width, channels), dtype)
        filled = np.zeros((height, width), bool)
        for t in m.iter("tile"):
            x, y = int(t.get("x")), int(t.get("y"))  # tile indices
            x0, y0 = x * tile, y * tile
            tw, th = min(tile, width - x0), min(tile, height - y0)
            raw = _chunk(data, t_off, int(t.get("chunk")))
            assert len(raw) == tw * th * channels * dtype.itemsize, f"map {m.get('name')} tile {x},{y}: size"
            out[y0: y0 + th, x0: x0 + tw] = np.frombuffer(raw, dtype).reshape(th, tw, channels)
            filled[y0: y0 + th, x0: x0 + tw] = True
        assert filled.all(), f"map {m.get('name')}: tiles missing"
        maps[m.get("name")] = out
    return root, maps
