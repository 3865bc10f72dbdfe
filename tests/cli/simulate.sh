#!/usr/bin/env bash
# spax simulate and spax capture check: a small capture, its frames read back independently,
# and damaged captures reported in full.
. "$(dirname "$0")/lib.bash"

"$SPAX" simulate --material builtin:tile --material-resolution 48 --device builtin:tac7 --resolution 24 --turntable-steps 2 \
  --seed 3 -o "$T/cap" --quiet || fail "spax simulate"
"$SPAX" capture check "$T/cap" >"$T/check" || fail "spax capture check rejects its own capture"
grep -q "904 frames in 8 files" "$T/check" || fail "capture check summary: $(cat "$T/check")"
"$SPAX" info "$T/cap/truth.spax" >/dev/null || fail "the ground truth is not a readable .spax"
"$PY" - "$T/cap" <<'PY' || fail "frames are not 16-bit pages of the cameras' size"
import sys, OpenImageIO as oiio
i = oiio.ImageInput.open(sys.argv[1] + "/cam2_step1.tif"); n = 0
while i.seek_subimage(n, 0):
    s = i.spec(); assert (s.width, s.height, s.nchannels, str(s.format)) == (24, 24, 1, "uint16"), s.format; n += 1
assert n == 113, n  # 30 LEDs + 40 filtered + 40 patterns + 3 dark (4, 20, 50 ms)
PY
"$SPAX" simulate --material builtin:tile --material-resolution 48 --resolution 24 --turntable-steps 2 --seed 3 -o "$T/again" --quiet
for f in "$T"/cap/*.tif; do cmp -s "$f" "$T/again/$(basename "$f")" || fail "the same seed must give the same frames ($f)"; done

"$SPAX" simulate --material builtin:tile --material-resolution 32 --resolution 16 --turntable-steps 1 --white-leds 5 --filtered-leds 1 \
  --filters 3 --projector off -o "$T/small" --quiet || fail "simulate with counts"
"$SPAX" capture check "$T/small" >"$T/small.txt"
grep -q "40 frames in 4 files" "$T/small.txt" || fail "4 cameras × (5 LEDs + 1 × 3 filters + 2 dark) = 40 frames: $(cat "$T/small.txt")"
expect_error 2 "already exists" -- "$SPAX" simulate --material builtin:tile --resolution 24 -o "$T/cap"
expect_error 2 "use on or off" -- "$SPAX" simulate --material builtin:tile --noise maybe -o "$T/x1"
expect_error 2 "--resolution 2 must be 8..8192" -- "$SPAX" simulate --material builtin:tile --resolution 2 -o "$T/x2"
expect_error 2 "unknown built-in material" -- "$SPAX" simulate --material builtin:marble -o "$T/x3"
[ ! -e "$T/x1" ] && [ ! -e "$T/x2" ] && [ ! -e "$T/x3" ] || fail "output written despite an error"

cp -r "$T/cap" "$T/broken"
rm "$T/broken/cam1_step0.tif"
sed -i 's/width="24" height="24"/width="25" height="24"/' "$T/broken/manifest.xml"
expect_error 2 "problems:" -- "$SPAX" capture check "$T/broken"
grep -q "cam1_step0.tif: cannot open" "$T/err" || fail "the missing file is not listed: $(head -c 400 "$T/err")"
grep -q "but camera cam0 is 25x24" "$T/err" || fail "the size mismatch is not listed: $(head -c 400 "$T/err")"
sed -i 's/exposure_s="0.004"/exposure_s="-1"/' "$T/broken/manifest.xml"
expect_error 2 "exposure_s = -1 is outside" -- "$SPAX" capture check "$T/broken"
expect_error 2 "manifest.xml: cannot open" -- "$SPAX" capture check "$T/none"
finish
