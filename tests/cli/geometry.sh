#!/usr/bin/env bash
# spax geometry: a small virtual capture to a height raster, read back independently (numpy +
# OpenImageIO, and the PLY by its header); refused captures.
. "$(dirname "$0")/lib.bash"

"$SPAX" simulate --material builtin:tile --material-resolution 128 --resolution 64 --turntable-steps 2 --white-leds 1 --filtered-leds 0 \
  -o "$T/cap" --quiet || fail "simulate"
"$SPAX" geometry "$T/cap" -o "$T/h.exr" --points "$T/p.ply" >"$T/log" 2>&1 || fail "spax geometry: $(cat "$T/log")"
grep -q "height raster 120x120 at 1.000 mm" "$T/log" || fail "summary: $(cat "$T/log")"
"$PY" - "$T" <<'PY' || fail "outputs"
import sys, re, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
log = open(f"{d}/log").read()
rmse = float(re.search(r"height RMSE ([0-9.]+) mm", log).group(1)); assert rmse < 0.2, rmse  # 64² cameras
b = oiio.ImageBuf(f"{d}/h.exr"); names = list(b.spec().channelnames)
assert sorted(names) == ["confidence", "height", "normal.x", "normal.y", "normal.z"], names
assert b.spec().getattribute("spax:pitch_mm") == "1", b.spec().getattribute("spax:pitch_mm")
px = b.get_pixels(oiio.FLOAT); h = px[:, :, names.index("height")]; n = px[:, :, [names.index(c) for c in ("normal.x", "normal.y", "normal.z")]]
assert np.all(np.isfinite(h)) and -1 < h.min() and h.max() < 5, (h.min(), h.max())
assert np.allclose(np.linalg.norm(n, axis=2), 1, atol=1e-5)
raw = open(f"{d}/p.ply", "rb").read(); head = raw[:raw.index(b"end_header\n") + 11].decode()
count = int(re.search(r"element vertex (\d+)", head).group(1))
pts = np.frombuffer(raw[len(head):], dtype="<f4").reshape(count, 4)
assert count > 5000 and abs(np.median(pts[:, 2]) - np.median(h)) < 0.5, (count, np.median(pts[:, 2]))
PY

"$SPAX" simulate --material builtin:tile --material-resolution 32 --resolution 16 --turntable-steps 1 --white-leds 1 --filtered-leds 0 \
  --projector off -o "$T/noproj" --quiet
expect_error 2 "has no projector" -- "$SPAX" geometry "$T/noproj" -o "$T/x.exr"
cp -r "$T/cap" "$T/missing"
grep -v 'pattern="7"' "$T/cap/manifest.xml" >"$T/missing/manifest.xml"
expect_error 2 "camera cam0, turntable step 0 has no frame of pattern 7 \(col07i\)" -- "$SPAX" geometry "$T/missing" -o "$T/x.exr"
cp -r "$T/cap" "$T/moved"
sed -i 's/\(<projector[^>]*><pose r="[^"]*" \)t_mm="[^"]*"/\1t_mm="0 300 400"/' "$T/moved/manifest.xml"
grep -q 't_mm="0 300 400"' "$T/moved/manifest.xml" || fail "could not move the projector in the manifest"
expect_error 2 "pixels decoded, but no camera ray met its projector ray" -- "$SPAX" geometry "$T/moved" -o "$T/x.exr"
expect_error 2 "--pitch -1: must be positive" -- "$SPAX" geometry "$T/cap" -o "$T/x.exr" --pitch -1
[ ! -e "$T/x.exr" ] || fail "a refused capture left x.exr behind"
ls "$T" | grep -q tmp- && fail "temporary files left behind"
finish
