#!/usr/bin/env bash
# spax audit and spax render: outputs, the independent check of the naive sRGB error table on
# the CIE test colour samples, and bad input (exit 2, nothing written).
. "$(dirname "$0")/lib.bash"
here=$(cd "$(dirname "$0")" && pwd)
data="$here/../../data"

"$SPAX" audit builtin:chart --spectra "$data/cie_tcs_5nm.csv" --illuminants A,D65,F4,HP1,LED-B3 --size 64x64 -o "$T/tcs" >"$T/log" 2>&1 \
  || fail "audit builtin:chart: $(tail -n 2 "$T/log")"
for f in audit.json index.html A_spectral.png A_rgb.png A_de00.png HP1_de00.png; do [ -s "$T/tcs/$f" ] || fail "missing $f"; done
json_check "$T/tcs/audit.json" '[i["name"] for i in j["illuminants"]]==["A","D65","F4","HP1","LED-B3"] and j["rgb_space"]=="srgb" and j["rgb_method"]=="naive"'
json_check "$T/tcs/audit.json" 'all(len(i["patches"])==15 and set(i["deltaE00"])>={"mean","median","p95","max"} for i in j["illuminants"])'
json_check "$T/tcs/audit.json" 'j["illuminants"][1]["deltaE00"]["max"]<1e-3'
"$PY" "$here/audit_independent.py" "$data" "$data/cie_tcs_5nm.csv" "$T/tcs/audit.json" A D65 F4 HP1 LED-B3 >"$T/indep" \
  || fail "audit differs from the independent computation: $(cat "$T/indep")"
grep -q 'TCS01' "$T/tcs/index.html" && grep -q '<svg' "$T/tcs/index.html" || fail "index.html lacks the patch table or the SPD plot"

"$SPAX" audit builtin:chart --spectra "$data/cie_tcs_5nm.csv" --illuminants HP1 --rgb-method prefiltered --rgb-space sharp --size 32x32 -o "$T/pre" >/dev/null \
  || fail "audit prefiltered"
json_check "$T/pre/audit.json" 'j["illuminants"][0]["deltaE00"]["max"]<1e-3 and j["rgb_space"]=="sharp"'
"$SPAX" audit builtin:tile --resolution 64 --illuminants A,D65 --size 96x96 -o "$T/tile" >/dev/null || fail "audit builtin:tile"
json_check "$T/tile/audit.json" 'any(r["name"]=="green-retouch" for r in j["illuminants"][0]["regions"])'

"$SPAX" render builtin:tile --resolution 64 --illuminant F4 --light dir:30,45 --view 20,10 --size 64x48 -o "$T/t.png" || fail "render png"
"$SPAX" render builtin:tile --resolution 64 --illuminant A --light point:60,60,200 --intensity 40000 --mode rgb --camera pinhole --size 32x32 -o "$T/t.exr" \
  || fail "render exr"
"$PY" - "$T/t.png" "$T/t.exr" <<'PY' || fail "rendered images have the wrong size or channels"
import sys, OpenImageIO as oiio
a = oiio.ImageInput.open(sys.argv[1]); s = a.spec(); assert (s.width, s.height, s.nchannels) == (64, 48, 3)
b = oiio.ImageInput.open(sys.argv[2]); s = b.spec(); assert (s.width, s.height) == (32, 32) and list(s.channelnames) == ["X", "Y", "Z"]
px = b.read_image("float"); assert px.max() > 0.01
PY
# Anti-aliased EXR: X, Y, Z and the coverage A, which is 1 inside, 0 on the background and in
# between on the silhouette; XYZ there is the mean over rays (misses 0), so the PNG blends grey.
"$SPAX" render builtin:tile --resolution 64 --illuminant D65 --view 30,20 --size 48x48 --spp 9 -o "$T/aa.exr" --quiet || fail "render --spp 9 exr"
"$SPAX" render builtin:tile --resolution 64 --illuminant D65 --view 30,20 --size 48x48 --spp 1 -o "$T/one.exr" --quiet || fail "render --spp 1 exr"
"$SPAX" render builtin:tile --resolution 64 --illuminant D65 --view 30,20 --size 48x48 --filter nearest -o "$T/nearest.png" --quiet || fail "render --filter nearest"
"$PY" - "$T/aa.exr" "$T/one.exr" <<'PY' || fail "anti-aliased EXR"
import sys, numpy as np, OpenImageIO as oiio
a = oiio.ImageBuf(sys.argv[1]); assert list(a.spec().channelnames) == ["X", "Y", "Z", "A"], a.spec().channelnames
b = oiio.ImageBuf(sys.argv[2]); assert list(b.spec().channelnames) == ["X", "Y", "Z"]
pa, pb = a.get_pixels(oiio.FLOAT), b.get_pixels(oiio.FLOAT)
cov = pa[:, :, 3]
assert (cov == 1).sum() > 1000 and (cov == 0).sum() > 50 and ((cov > 0) & (cov < 1)).sum() > 40, ((cov == 1).sum(), (cov == 0).sum())
assert np.all(pa[:, :, :3][cov == 0] == 0)
# The same picture: 9 rays per pixel against one, over pixels fully covered in both.
full = (cov == 1) & (pb[:, :, 1] > 0)
assert abs(pa[:, :, 1][full].mean() / pb[:, :, 1][full].mean() - 1) < 0.02
PY
expect_error 2 "--spp 0: rays per pixel must be between 1 and 256" -- "$SPAX" render builtin:tile --illuminant D65 --spp 0 -o "$T/x20.png"
expect_error 2 "--spp 300: rays per pixel must be between 1 and 256" -- "$SPAX" render builtin:tile --illuminant D65 --spp 300 -o "$T/x21.png"
expect_error 2 "--filter 'cubic': use bilinear or nearest" -- "$SPAX" audit builtin:tile --filter cubic -o "$T/x22"
[ -e "$T/x20.png" ] || [ -e "$T/x22" ] && fail "a refused render or audit left its output"
"$SPAX" render --help | grep -q usage || fail "render --help"
"$SPAX" audit --help | grep -q usage || fail "audit --help"

expect_error 2 "unknown built-in material 'builtin:marble'" -- "$SPAX" audit builtin:marble -o "$T/x1"
expect_error 2 "unknown illuminant 'D66'" -- "$SPAX" audit builtin:tile --illuminants A,D66 -o "$T/x2"
expect_error 2 "needs spectra" -- "$SPAX" audit builtin:chart -o "$T/x3"
expect_error 2 "not above the horizon" -- "$SPAX" render builtin:tile --illuminant D65 --light dir:95,0 -o "$T/x4.png"
expect_error 2 "not above the heightfield" -- "$SPAX" render builtin:tile --illuminant D65 --light point:10,10,-5 -o "$T/x5.png"
expect_error 2 "image size 0x10" -- "$SPAX" render builtin:tile --illuminant D65 --size 0x10 -o "$T/x6.png"
expect_error 2 "not a finite number" -- "$SPAX" render builtin:tile --illuminant D65 --view nan,0 -o "$T/x7.png"
expect_error 2 "not a finite number" -- "$SPAX" render builtin:tile --illuminant D65 --intensity inf -o "$T/x8.png"
expect_error 2 "must be positive" -- "$SPAX" render builtin:tile --illuminant D65 --intensity -1 -o "$T/x9.png"
expect_error 2 "must end in .png or .exr" -- "$SPAX" render builtin:tile --illuminant D65 -o "$T/x10.tif"
expect_error 2 "unknown RGB space" -- "$SPAX" audit builtin:tile --rgb-space adobe -o "$T/x11"
expect_error 2 "use naive or prefiltered" -- "$SPAX" audit builtin:tile --rgb-method clever -o "$T/x12"
expect_error 2 "above the horizon" -- "$SPAX" audit builtin:tile --light-theta 90 -o "$T/x13"
expect_error 2 "resolution 4 must be" -- "$SPAX" render builtin:tile --resolution 4 --illuminant D65 -o "$T/x14.png"
expect_error 2 "view inclination" -- "$SPAX" render builtin:tile --illuminant D65 --view 90,0 -o "$T/x15.png"
for k in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15; do
  [ ! -e "$T/x$k" ] && [ ! -e "$T/x$k.png" ] && [ ! -e "$T/x$k.tif" ] || fail "output x$k written despite the error"
done
[ -z "$(ls -A "$T" | grep tmp)" ] || fail "temporary files left behind: $(ls -A "$T")"
finish
