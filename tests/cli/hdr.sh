#!/usr/bin/env bash
# spax hdr merge: synthetic RGB brackets from a known gamma camera, read back and compared with
# the true irradiance (independently of spax, by numpy + OpenImageIO); every refused input.
. "$(dirname "$0")/lib.bash" "$1"

"$PY" - "$T" <<'PY' || fail "could not write the brackets"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; rng = np.random.default_rng(3)
E = np.exp(rng.uniform(-4, 2, (48, 64, 3))); np.save(f"{d}/truth.npy", E)
def save(name, a, channels=3, fmt=oiio.UINT8):
    b = oiio.ImageBuf(oiio.ImageSpec(a.shape[1], a.shape[0], channels, fmt)); b.set_pixels(oiio.ROI(), a); assert b.write(f"{d}/{name}")
for k, t in enumerate([1/64, 1/16, 1/4, 1, 4]):
    save(f"e{k}.png", np.clip(255 * np.clip(E * t, 0, 1) ** (1 / 2.2) + rng.normal(0, 0.5, E.shape), 0, 255).astype(np.uint8))
save("small.png", np.zeros((10, 10, 3), np.uint8))
save("rgba.png", np.zeros((48, 64, 4), np.uint8), 4)
save("white.png", np.full((48, 64, 3), 255, np.uint8))
PY

# Debevec response: irradiance within 3 % rms of the truth once the free scale is removed.
"$SPAX" hdr merge "$T"/e{0,1,2,3,4}.png --exposure-times 0.015625 0.0625 0.25 1 4 --response debevec \
  --response-out "$T/curve.csv" -o "$T/m.exr" >"$T/log" 2>&1 || fail "debevec merge: $(cat "$T/log")"
[ "$(head -n1 "$T/curve.csv")" = "value,g_r,g_g,g_b" ] || fail "curve header: $(head -n1 "$T/curve.csv")"
[ "$(grep -c '^[0-9]' "$T/curve.csv")" = 256 ] || fail "curve.csv needs 256 rows"
"$PY" - "$T" <<'PY' || fail "merged irradiance is off"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; E = np.load(f"{d}/truth.npy")
m = oiio.ImageBuf(f"{d}/m.exr").get_pixels(oiio.FLOAT)
assert m.shape == E.shape, m.shape
r = m / E; r /= np.median(r)
rms = np.sqrt(np.mean((r - 1) ** 2)); print("relative rms", rms); assert rms < 0.03, rms
g = np.loadtxt(f"{d}/curve.csv", delimiter=",", skiprows=1)
z = np.arange(24, 241); err = g[z, 1:] - 2.2 * np.log(z / 255.0)[:, None]; err -= np.median(err, axis=0)
e = np.abs(np.expm1(err)); print("curve error median", np.median(e), "max", e.max()); assert np.median(e) < 0.01 and e.max() < 0.05, e.max()
PY
# The linear response runs too and writes Y for grey... here RGB.
"$SPAX" hdr merge "$T"/e0.png "$T"/e1.png --exposure-times 1 2 --response linear -o "$T/lin.exr" >/dev/null || fail "linear merge"
# --quiet, which every long-running command takes: nothing on stdout, the same image.
"$SPAX" hdr merge "$T"/e0.png "$T"/e1.png --exposure-times 1 2 --response linear --quiet -o "$T/lin-quiet.exr" >"$T/quiet.out" || fail "merge --quiet"
[ -s "$T/quiet.out" ] && fail "merge --quiet printed"
cmp -s "$T/lin.exr" "$T/lin-quiet.exr" || fail "merge --quiet wrote another image"

# Any order: the brackets given longest first merge to the same bytes; the same file twice is refused.
"$SPAX" hdr merge "$T"/e{4,3,2,1,0}.png --exposure-times 4 1 0.25 0.0625 0.015625 --response debevec -o "$T/reversed.exr" >/dev/null || fail "reversed order"
cmp -s "$T/m.exr" "$T/reversed.exr" || fail "the brackets in reverse order merge differently"
expect_error 2 "e0.png: given twice \(also as .*e0.png\)" -- "$SPAX" hdr merge "$T"/e0.png "$T"/e1.png "$T"/../"$(basename "$T")"/e0.png --exposure-times 1 2 3 -o "$T/x.exr"
expect_error 2 "small.png: 10x10, 3 channel\(s\), 8-bit, but .*e0.png is 64x48" -- "$SPAX" hdr merge "$T"/e0.png "$T"/small.png --exposure-times 1 2 -o "$T/x.exr"
expect_error 2 "3 times for 2 images" -- "$SPAX" hdr merge "$T"/e0.png "$T"/e1.png --exposure-times 1 2 3 -o "$T/x.exr"
expect_error 2 "rgba.png: has an alpha channel" -- "$SPAX" hdr merge "$T"/e0.png "$T"/rgba.png --exposure-times 1 2 -o "$T/x.exr"
cp "$T/white.png" "$T/white2.png"
expect_error 2 "every pixel of channel R is clipped" -- "$SPAX" hdr merge "$T"/white.png "$T"/white2.png --exposure-times 1 2 --response linear -o "$T/x.exr"
expect_error 2 "no pixel has two usable" -- "$SPAX" hdr merge "$T"/white.png "$T"/white2.png --exposure-times 1 2 --response debevec -o "$T/x.exr"
expect_error 2 "truth.npy: cannot read as a photograph" -- "$SPAX" hdr merge "$T"/e0.png "$T"/truth.npy --exposure-times 1 2 -o "$T/x.exr"
expect_error 2 "--response robertson was removed: without a smoothness term" -- "$SPAX" hdr merge "$T"/e0.png "$T"/e1.png --exposure-times 1 2 --response robertson -o "$T/x.exr"
expect_error 2 "--response 'gamma'" -- "$SPAX" hdr merge "$T"/e0.png "$T"/e1.png --exposure-times 1 2 --response gamma -o "$T/x.exr"
[ ! -e "$T/x.exr" ] || fail "a refused merge left x.exr behind"

# Photographs through OpenImageIO: JPEGs with EXIF exposure times (no other argument: the times
# from EXIF, the curve recovered since they are 8-bit), 16-bit TIFFs (linear by default), the
# aperture's and ISO's scaling, and refused files.
"$PY" - "$T" <<'PY' || fail "could not write the JPEG and TIFF brackets"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; rng = np.random.default_rng(4)
yy, xx = np.mgrid[0:48, 0:64]  # a smooth scene: JPEG keeps it (pixel noise it would not)
E = np.exp(-4 + 5.5 * (0.7 * xx / 63 + 0.3 * yy / 47))[..., None] * np.array([1.0, 0.8, 0.6]); np.save(f"{d}/jpeg_truth.npy", E)
def save(name, a, fmt, **exif):
    spec = oiio.ImageSpec(a.shape[1], a.shape[0], 3, fmt)
    for k, v in exif.items(): spec.attribute(k.replace("_", ":"), v)
    b = oiio.ImageBuf(spec); b.set_pixels(oiio.ROI(), a); assert b.write(f"{d}/{name}"), b.geterror()
# Times as a camera's dial gives them (OpenImageIO 2.4's JPEG writer turns exact binary fractions
# such as 1/4 into an infinite EXIF rational, which the reader rightly refuses).
for k, t in enumerate([1 / 250, 1 / 60, 1 / 15, 0.3]):
    save(f"IMG_{k}.JPG", np.clip(255 * np.clip(E * t * 16, 0, 1) ** (1 / 2.2), 0, 255).astype(np.uint8), oiio.UINT8,
         ExposureTime=t, FNumber=8.0, Exif_PhotographicSensitivity=100)
    save(f"lin_{k}.tif", np.clip(65535 * np.clip(E * t * 16, 0, 1), 0, 65535).astype(np.uint16), oiio.UINT16, ExposureTime=t)
    # The same light through another aperture and ISO: 0.3 s at f/8 ISO 100 = 0.075 s at f/4 = 0.01875 s at f/4 ISO 400.
    if k == 3:
        save("ap_0.JPG", np.clip(255 * np.clip(E * t * 16, 0, 1) ** (1 / 2.2), 0, 255).astype(np.uint8), oiio.UINT8, ExposureTime=0.075, FNumber=4.0, Exif_PhotographicSensitivity=100)
        save("ap_1.JPG", np.clip(255 * np.clip(E * t * 16, 0, 1) ** (1 / 2.2), 0, 255).astype(np.uint8), oiio.UINT8, ExposureTime=0.01875, FNumber=4.0, Exif_PhotographicSensitivity=400)
save("other_size.JPG", np.zeros((10, 10, 3), np.uint8), oiio.UINT8, ExposureTime=0.01)
PY
"$SPAX" hdr merge "$T"/IMG_3.JPG "$T"/IMG_1.JPG "$T"/IMG_0.JPG "$T"/IMG_2.JPG -o "$T/jpeg.exr" >"$T/jpeg.log" 2>&1 || fail "JPEGs with no other argument: $(cat "$T/jpeg.log")"
grep -q "exposure times from EXIF ExposureTime:" "$T/jpeg.log" && grep -q "(debevec response)" "$T/jpeg.log" || fail "JPEG merge log: $(cat "$T/jpeg.log")"
"$SPAX" hdr merge "$T"/IMG_{0,1,2,3}.JPG --exposure-times 0.004 0.01666666667 0.06666666667 0.3 -o "$T/jpeg_given.exr" >/dev/null || fail "JPEGs with times"
"$SPAX" hdr merge "$T"/lin_{0,1,2,3}.tif -o "$T/tif.exr" >"$T/tif.log" 2>&1 || fail "16-bit TIFFs: $(cat "$T/tif.log")"
grep -q "(linear response)" "$T/tif.log" || fail "16-bit TIFFs are linear by default: $(cat "$T/tif.log")"
"$PY" - "$T" <<'PY' || fail "JPEG and TIFF merges"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; E = np.load(f"{d}/jpeg_truth.npy")
a = oiio.ImageBuf(f"{d}/jpeg.exr"); b = oiio.ImageBuf(f"{d}/jpeg_given.exr")
assert "linear camera values" in a.spec().getattribute("spax:values") and a.spec().getattribute("spax:exposure_times") == "EXIF ExposureTime"
ra, rb = a.get_pixels(oiio.FLOAT), b.get_pixels(oiio.FLOAT)
assert np.abs(ra / rb - 1).max() < 1e-3, np.abs(ra / rb - 1).max()  # EXIF rationals: the same times to 1e-5
t = oiio.ImageBuf(f"{d}/tif.exr").get_pixels(oiio.FLOAT)
ok = E * 16 * 0.3 < 1  # unclipped in the longest exposure
r = t[ok] / E[ok]; r /= np.median(r); assert np.sqrt(np.mean((r - 1) ** 2)) < 0.01, np.sqrt(np.mean((r - 1) ** 2))
r = ra / E; r /= np.median(r); rms = np.sqrt(np.mean((r - 1) ** 2)); print("JPEG relative rms", rms); assert rms < 0.05, rms
PY
"$SPAX" hdr merge "$T"/IMG_3.JPG "$T"/ap_0.JPG "$T"/ap_1.JPG --response linear -o "$T/ap.exr" >"$T/ap.log" 2>&1 || fail "aperture and ISO: $(cat "$T/ap.log")"
grep -q "scaled by the aperture (f-number) relative to .*IMG_3.JPG, scaled by the ISO" "$T/ap.log" || fail "aperture and ISO log: $(cat "$T/ap.log")"
"$PY" - "$T/ap.log" <<'PY' || fail "0.075 s at f/4 and 0.01875 s at f/4 ISO 400 equal 0.3 s at f/8: $(cat "$T/ap.log")"
import re, sys
t = [float(v) for v in re.findall(r"\.JPG ([0-9.e-]+)", open(sys.argv[1]).readline())]
assert len(t) == 3 and all(abs(v / 0.3 - 1) < 1e-4 for v in t), t
PY
# A colour matrix (as spax color calibrate writes it): here linear sRGB → XYZ under D65, so XYZ
# out is that matrix times the camera values, and sRGB out gives the camera values back.
printf '# white_xyz 95.047 100 108.883 (D65)\nband,X,Y,Z\n1,41.24,21.26,1.93\n2,35.76,71.52,11.92\n3,18.05,7.22,95.05\n' >"$T/srgb_matrix.csv"
"$SPAX" hdr merge "$T"/lin_{0,1,2,3}.tif --colour-matrix "$T/srgb_matrix.csv" -o "$T/xyz.exr" >/dev/null || fail "merge with a colour matrix"
"$SPAX" hdr merge "$T"/lin_{0,1,2,3}.tif --colour-matrix "$T/srgb_matrix.csv" --colour srgb -o "$T/srgb.exr" >/dev/null || fail "merge to sRGB"
"$PY" - "$T" <<'PY' || fail "colour-matrix merges"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
cam = oiio.ImageBuf(f"{d}/tif.exr").get_pixels(oiio.FLOAT)
x = oiio.ImageBuf(f"{d}/xyz.exr"); assert list(x.spec().channelnames) == ["X", "Y", "Z"], x.spec().channelnames
assert x.spec().getattribute("spax:values").startswith("CIE 1931 XYZ (white of D65 at Y = 100)"), x.spec().getattribute("spax:values")
M = np.array([[41.24, 35.76, 18.05], [21.26, 71.52, 7.22], [1.93, 11.92, 95.05]])
assert np.allclose(x.get_pixels(oiio.FLOAT), cam @ M.T, rtol=1e-5, atol=1e-6)
s = oiio.ImageBuf(f"{d}/srgb.exr"); assert list(s.spec().channelnames) == ["R", "G", "B"]
assert s.spec().getattribute("spax:values").startswith("linear sRGB (D65 white at 1, Bradford from the matrix's D65)")
# The matrix's rounded primaries against spax's own sRGB: within 0.1 %.
assert np.allclose(s.get_pixels(oiio.FLOAT), cam, rtol=1e-3, atol=1e-5), np.abs(s.get_pixels(oiio.FLOAT) / cam - 1).max()
PY
head -n 4 "$T/srgb_matrix.csv" >"$T/two_bands.csv"
expect_error 2 "two_bands.csv: 2 bands, but the images have 3 channel\(s\)" -- "$SPAX" hdr merge "$T"/lin_{0,1}.tif --colour-matrix "$T/two_bands.csv" --response-out "$T/x.csv" -o "$T/x.exr"
[ ! -e "$T/x.csv" ] || fail "a refused merge wrote its curve"
expect_error 2 "--colour applies with --colour-matrix" -- "$SPAX" hdr merge "$T"/lin_{0,1}.tif --colour srgb -o "$T/x.exr"
head -c $(( $(stat -c %s "$T/IMG_0.JPG") / 2 )) "$T/IMG_0.JPG" >"$T/cut.JPG"
expect_error 2 "cut.JPG: cannot read .*Premature end of JPEG" -- "$SPAX" hdr merge "$T"/IMG_0.JPG "$T"/cut.JPG -o "$T/x.exr"
printf 'not a raw file at all' >"$T/unknown.CR2"
expect_error 2 "unknown.CR2: cannot read as a photograph" -- "$SPAX" hdr merge "$T"/IMG_0.JPG "$T"/unknown.CR2 -o "$T/x.exr"
expect_error 2 "other_size.JPG: 10x10, 3 channel\(s\), 8-bit, but .*IMG_0.JPG is 64x48" -- "$SPAX" hdr merge "$T"/IMG_0.JPG "$T"/other_size.JPG -o "$T/x.exr"
expect_error 2 "e0.png: no exposure time in its metadata \(EXIF ExposureTime; PNG is read without metadata\); give --exposure-times" -- "$SPAX" hdr merge "$T"/e0.png "$T"/e1.png -o "$T/x.exr"
[ ! -e "$T/x.exr" ] || fail "a refused photograph merge left x.exr behind"

# spax hdr CAPTURE: a small virtual capture to calibrated frames.
"$SPAX" simulate --material builtin:tile --material-resolution 64 --resolution 64 --turntable-steps 1 --exposures 3 --white-leds 4 \
  --filtered-leds 1 --filters 3 --projector off --seed 2 -o "$T/cap" --quiet || fail "simulate"
"$SPAX" hdr "$T/cap" -o "$T/hdr" >"$T/hdr.log" 2>&1 || fail "spax hdr: $(cat "$T/hdr.log")"
grep -q "28 HDR frames (28 calibrated" "$T/hdr.log" || fail "summary: $(cat "$T/hdr.log")"
[ "$(ls "$T/hdr/frames" | wc -l)" = 28 ] || fail "4 cameras × (4 white + 3 filtered) = 28 frames: $(ls "$T/hdr/frames" | wc -l)"
json_check "$T/hdr/calibration.json" "len(j['frames']) == 28 and all(abs(s['relative_error']) < 0.01 for s in j['standards'])"
json_check "$T/hdr/calibration.json" "len(j['dark_levels']) == 4 * 4 and all(abs(d['mean_dn'] - d['model_dn']) < 0.1 for d in j['dark_levels'])"
json_check "$T/hdr/calibration.json" "all(f['scale_from'] == f['name'].split('_')[0] for f in j['frames'])"
"$PY" - "$T" <<'PY' || fail "calibrated frames"
import sys, csv, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/hdr/frames.csv")))
assert len(rows) == 28 and all(r["unit"] == "white-diffuser" for r in rows), rows[0]
b = oiio.ImageBuf(f"{d}/hdr/frames/cam0_step0_w0.exr"); names = list(b.spec().channelnames)
assert sorted(names) == ["flags", "value", "variance"], names
px = b.get_pixels(oiio.FLOAT); v = px[:, :, names.index("value")]; var = px[:, :, names.index("variance")]
assert v.shape == (64, 64) and np.all(np.isfinite(v)) and 0.2 < np.percentile(v, 99) < 3, np.percentile(v, 99)
assert np.all(var[np.isfinite(var)] >= 0)
PY
# A manifest without gain and read noise: estimated by photon transfer; at 64² with 4 LEDs (~30 000
# pixel pairs per camera, ~10 000 for the steep cam3) within 8 % of the truth (2.5, 2.5); the 128² unit test asserts 3 %.
cp -r "$T/cap" "$T/nogain"
sed -i 's/ gain_e_per_dn="[^"]*" read_noise_e="[^"]*"//' "$T/nogain/manifest.xml"
grep -q gain_e_per_dn "$T/nogain/manifest.xml" && fail "sed did not remove the gain"
"$SPAX" hdr "$T/nogain" -o "$T/hdr2" --quiet || fail "spax hdr without gain"
json_check "$T/hdr2/calibration.json" "len(j['noise_estimates']) == 4 and all(abs(e['gain_e_per_dn'] / 2.5 - 1) < 0.08 and abs(e['read_noise_e'] / 2.5 - 1) < 0.08 for e in j['noise_estimates']) and all(abs(s['relative_error']) < 0.01 for s in j['standards'])"
expect_error 2 "already exists" -- "$SPAX" hdr "$T/cap" -o "$T/hdr"
cp -r "$T/cap" "$T/nostd"
sed -i 's/x_mm="-65"/x_mm="-565"/g; s/x_mm="65"/x_mm="565"/g' "$T/nostd/manifest.xml"
expect_error 2 "cam0_step0.tif#0 \(camera cam0, light w0\): no reflectance standard in view" -- "$SPAX" hdr "$T/nostd" -o "$T/h2"
cp -r "$T/cap" "$T/cut"
head -c 20000 "$T/cap/cam1_step0.tif" >"$T/cut/cam1_step0.tif"
expect_error 2 "cam1_step0.tif" -- "$SPAX" hdr "$T/cut" -o "$T/h3"
[ ! -e "$T/h2" ] && [ ! -e "$T/h3" ] || fail "a refused capture left output behind"
ls "$T" | grep -q tmp- && fail "temporary files left behind"
finish
