#!/usr/bin/env python3
"""Resample a DFMF BTF (Bonn's !DFMF08FCR, header version 4, as spax convert writes it) to
another texel size and component count, independently of spax: its texels' SxV rows are taken
nearest from the source grid, the components beyond K are cut (the largest singular values stay),
and spax's header XML follows (heights bilinearly, pitch so that the extent stays). For building large test BTFs from small scans.
Usage: btf_resize.py IN.btf OUT.btf WIDTH HEIGHT K"""
import re
import struct
import sys

import numpy as np

src, dst, width, height, keep = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
b = open(src, "rb").read()
assert b[:10] == b"!DFMF08FCR", "not a DFMF file"
pos = 10
def get(fmt):
    global pos
    v = struct.unpack_from("<" + fmt, b, pos)
    pos += struct.calcsize("<" + fmt)
    return v if len(v) > 1 else v[0]
header_size = get("I")
header_start = pos - 4
assert get("I") == 4, "header version 4 only"
pos += 240 + 4 * 4 + 4  # names, ppmm and RGB scale, the cosine flag
xml_at = pos
xml_size = get("I")
xml = b[pos:pos + xml_size].decode()
names_at = pos = pos + xml_size
channels = get("I")
for _ in range(channels):
    name_size = get("I")
    pos += name_size
assert pos - header_start == header_size
views_at = pos
views = get("I")
for _ in range(views):
    pos += 8
    light_count = get("I")
    pos += 8 * light_count
lights = light_count  # spax writes one light set for every view
directions = b[views_at:pos]
w0, h0, rotations = get("III")
assert rotations == 0
components, model = get("I"), get("i")
colour = b[pos:pos + 48]
pos += 48
rows = views * lights

# The texel grid: the nearest source texel for each new one (the heights: bilinear, below).
ix = np.minimum(np.round(np.arange(width) * (w0 - 1) / max(width - 1, 1)).astype(int), w0 - 1)
iy = np.minimum(np.round(np.arange(height) * (h0 - 1) / max(height - 1, 1)).astype(int), h0 - 1)
source = (iy[:, None] * w0 + ix[None, :]).ravel()
def resample_heights(m):
    h = np.array([float(x) for x in m.group(2).split()], dtype=np.float64).reshape(h0, w0)
    # bilinearly, so that the surface keeps its slopes rather than growing steps that cast shadows
    x, y = np.linspace(0, w0 - 1, width), np.linspace(0, h0 - 1, height)
    h = np.array([np.interp(x, np.arange(w0), row) for row in h])
    h = np.array([np.interp(y, np.arange(h0), col) for col in h.T]).T
    return m.group(1) + " ".join(repr(float(np.float32(v))) for v in h.ravel()) + m.group(3)
xml = re.sub(r'(<heights values=")([^"]*)(")', resample_heights, xml)
pitch = re.search(r'pitch_mm="([^"]*)"', xml)
if pitch:
    xml = xml.replace(pitch.group(0), f'pitch_mm="{float(pitch.group(1)) * (w0 - 1) / (width - 1)!r}"')

# The header: as it was, with the new XML.
out = bytearray(b[10:xml_at]) + struct.pack("<I", len(xml.encode())) + xml.encode() + b[names_at:views_at]
out[0:4] = struct.pack("<I", len(out))
out = bytearray(b"!DFMF08FCR") + out + directions + struct.pack("<III", width, height, 0) + struct.pack("<Ii", min(components, keep), model) + colour
for c in range(channels):
    size, k, r, cols = get("B"), get("I"), get("I"), get("I")
    assert r == rows and cols == w0 * h0
    dtype = np.float16 if size == 2 else np.float32
    n = k * (1 + r + cols)
    f = np.frombuffer(b, dtype=dtype, count=n, offset=pos).astype(np.float32)
    pos += n * size
    S, U, SxV = f[:k], f[k:k + r * k].reshape(r, k), f[k + r * k:].reshape(cols, k)
    k2 = min(k, keep)
    out += struct.pack("<BIII", 4, k2, rows, width * height)
    out += S[:k2].tobytes() + np.ascontiguousarray(U[:, :k2]).tobytes() + np.ascontiguousarray(SxV[source, :k2]).tobytes()
assert pos == len(b), "bytes after the last channel"
open(dst, "wb").write(out)
