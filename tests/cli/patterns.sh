#!/usr/bin/env bash
# spax patterns: the set for a projector, decoded back independently (numpy), and bad input.
. "$(dirname "$0")/lib.bash"

"$SPAX" patterns --projector 100x37 -o "$T/p" >/dev/null || fail "spax patterns"
[ "$(ls "$T/p" | wc -l)" = 28 ] || fail "100x37 needs 2(7+6)+2 = 28 patterns, got $(ls "$T/p" | wc -l)"
"$PY" - "$T/p" <<'PY' || fail "the PNG stack does not decode to the projector's columns and rows"
import sys, glob, numpy as np, OpenImageIO as oiio
files = sorted(glob.glob(sys.argv[1] + "/*.png"))
img = [oiio.ImageBuf(f).get_pixels(oiio.UINT8)[:, :, 0] > 127 for f in files]
assert img[0].all() and not img[1].any()
def decode(start, bits):
    g = np.zeros(img[0].shape, np.int64)
    for b in range(bits):
        p, q = img[start + 2 * b], img[start + 2 * b + 1]
        assert (p != q).all()
        g = (g << 1) | p
    shift = 1
    while shift < 32:
        g ^= g >> shift; shift <<= 1
    return g
cols, rows = decode(2, 7), decode(2 + 14, 6)
h, w = img[0].shape
assert (cols == np.arange(w)[None, :]).all() and (rows == np.arange(h)[:, None]).all()
PY
expect_error 2 "must be 1..65536" -- "$SPAX" patterns --projector 0x10 -o "$T/x"
expect_error 2 "WIDTHxHEIGHT" -- "$SPAX" patterns --projector 848 -o "$T/x"
expect_error 2 "missing required option -o" -- "$SPAX" patterns --projector 8x8
finish
