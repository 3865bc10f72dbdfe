#!/usr/bin/env bash
# spax view: the page loads in headless Chromium (no network) without a console error, and its
# canvas for a fixed view and light matches spax render of the same (mean CIEDE2000 < 0.05, computed
# here in numpy from the two 8-bit PNGs), spectral and RGB pipeline alike, filtered bilinearly or
# not, with and without normal maps, Ward, dichromatic Blinn-Phong and a DFMF BTF (its component
# budget, and a 256² BTF's page from disk, with frame times printed); bad input is refused.
. "$(dirname "$0")/lib.bash"
SHOT="$(dirname "$0")/../tools/view_screenshot.mjs"

"$SPAX" view builtin:tile --resolution 64 -o "$T/v" >"$T/log" 2>&1 || fail "spax view: $(cat "$T/log")"
for f in index.html viewer.js material.js three.min.js; do [ -s "$T/v/$f" ] || fail "spax view wrote no $f"; done
while read -r ill light view mode; do
  name="$ill-${light/,/_}-${view/,/_}-$mode"
  SPAX_FRAMES=2 node "$SHOT" "$T/v/index.html" "illuminant=$ill&light=$light&view=$view&size=192x192&mode=$mode" "$T/page-$name.png" >"$T/console" 2>&1 ||
    fail "page ($name): $(cat "$T/console")"
  echo "SVBRDF page $name: $(grep frame: "$T/console")"
  "$SPAX" render builtin:tile --resolution 64 --illuminant "$ill" --light "dir:$light" --view "$view" --size 192x192 --mode "$mode" --spp 1 \
    -o "$T/render-$name.png" --quiet || fail "spax render ($name)"
done <<'LIST'
D65 35,60 20,0 spectral
A 50,200 0,0 spectral
FL4 30,120 10,45 rgb
LIST
# A material whose normal maps tilt every texel (up to 20°, seeded), as a scan's do: the shader's
# filter must mix them as directions exactly as the renderer does (checked from above, where the
# page and spax render hit the same points, and once obliquely).
"$SPAX" material builtin:tile --resolution 64 -o "$T/tile.spax" >/dev/null || fail "spax material"
"$SPAX" convert "$T/tile.spax" "$T/tilted" >/dev/null || fail "spax convert to EXR maps"
"$PY" - "$T/tilted/normal.exr" <<'PY' || fail "tilting the normal maps"
import sys, numpy as np, OpenImageIO as oiio
b = oiio.ImageBuf(sys.argv[1]); n = b.get_pixels(oiio.FLOAT)
rng = np.random.default_rng(3)
tilt, azimuth = np.radians(20) * np.sqrt(rng.random(n.shape[:2])), 2 * np.pi * rng.random(n.shape[:2])
n = np.stack([np.sin(tilt) * np.cos(azimuth), np.sin(tilt) * np.sin(azimuth), np.cos(tilt)], -1).astype(np.float32)
o = oiio.ImageOutput.create(sys.argv[1]); o.open(sys.argv[1], b.spec()); o.write_image(n); o.close()
PY
"$SPAX" view "$T/tilted" -o "$T/vt" >"$T/log" 2>&1 || fail "spax view of tilted normals: $(cat "$T/log")"
while read -r ill light view mode filter; do
  name="tilted-$ill-${light/,/_}-${view/,/_}-$mode-$filter"
  node "$SHOT" "$T/vt/index.html" "illuminant=$ill&light=$light&view=$view&size=192x192&mode=$mode&filter=$filter" "$T/page-$name.png" >"$T/console" 2>&1 ||
    fail "page ($name): $(cat "$T/console")"
  "$SPAX" render "$T/tilted" --illuminant "$ill" --light "dir:$light" --view "$view" --size 192x192 --mode "$mode" --spp 1 --filter "$filter" \
    -o "$T/render-$name.png" --quiet || fail "spax render ($name)"
done <<'LIST'
D65 40,30 0,0 spectral bilinear
A 30,120 0,0 spectral nearest
D65 40,30 25,200 spectral bilinear
LIST
# A dichromatic Blinn-Phong scan, drawn exactly (kd/π + Ks (n·h)^Ke with its own spectra).
"$SPAX" simulate --material builtin:tile --material-resolution 64 --resolution 64 --turntable-steps 1 --white-leds 12 --filtered-leds 1 --filters 3 \
  --exposures 1 -o "$T/bpcap" --quiet || fail "simulate for the dichromatic scan"
"$SPAX" scan "$T/bpcap" -o "$T/bp.spax" --model blinn-phong --pitch 2 --quiet || fail "scan --model blinn-phong"
"$SPAX" view "$T/bp.spax" -o "$T/vbp" >"$T/log" 2>&1 || fail "spax view of the dichromatic scan: $(cat "$T/log")"
while read -r ill light view; do
  name="bp-$ill-${light/,/_}-${view/,/_}-spectral"
  node "$SHOT" "$T/vbp/index.html" "illuminant=$ill&light=$light&view=$view&size=192x192&mode=spectral" "$T/page-$name.png" >"$T/console" 2>&1 ||
    fail "page ($name): $(cat "$T/console")"
  "$SPAX" render "$T/bp.spax" --illuminant "$ill" --light "dir:$light" --view "$view" --size 192x192 --spp 1 -o "$T/render-$name.png" --quiet || fail "spax render ($name)"
done <<'LIST'
D65 35,60 0,0
A 50,200 0,0
FL4 30,120 20,45
LIST
# A BTF scan (DFMF, Dome 1 sampling, 16 components in 4 spectral channels) decoded in the shader.
"$SPAX" scan "$T/bpcap" -o "$T/btf.spax" --model btf --pitch 2 --quiet || fail "scan --model btf"
"$SPAX" view "$T/btf.spax" -o "$T/vbtf" >"$T/log" 2>&1 || fail "spax view of the BTF scan: $(cat "$T/log")"
grep -q "BTF: 16 of 16 components per channel kept; decoded relative RMS error of the cut 0$" "$T/log" || fail "BTF summary: $(cat "$T/log")"
grep -q "bytes (272 per texel and [0-9]* shared)" "$T/log" || fail "page weight: $(cat "$T/log")"
while read -r ill light view mode; do
  name="btf-$ill-${light/,/_}-${view/,/_}-$mode"
  SPAX_FRAMES=1 node "$SHOT" "$T/vbtf/index.html" "illuminant=$ill&light=$light&view=$view&size=192x192&mode=$mode" "$T/page-$name.png" >"$T/console" 2>&1 ||
    fail "page ($name): $(cat "$T/console")"
  echo "BTF page $name: $(grep frame: "$T/console")"
  "$SPAX" render "$T/btf.spax" --illuminant "$ill" --light "dir:$light" --view "$view" --size 192x192 --mode "$mode" --spp 1 -o "$T/render-$name.png" --quiet ||
    fail "spax render ($name)"
done <<'LIST'
D65 35,60 0,0 spectral
FL4 50,200 20,45 rgb
LIST
# The component budget: 5 of 16 kept, and what that costs, said by the command and the page.
"$SPAX" view "$T/btf.spax" -o "$T/vcut" --btf-components 5 >"$T/log" 2>&1 || fail "spax view --btf-components 5: $(cat "$T/log")"
cut_error=$(sed -n 's/^BTF: 5 of 16 components per channel kept; decoded relative RMS error of the cut \(.*\)$/\1/p' "$T/log")
"$PY" -c "import sys; e = float(sys.argv[1]); assert 1e-4 < e < 0.2, e" "$cut_error" || fail "cut error '$cut_error': $(cat "$T/log")"
grep -q '"components":5,"stored_components":16' "$T/vcut/material.js" || fail "the page does not hold 5 components"
# Page weight: a 256² BTF of 8 components per channel (the scan's factors resampled to 256² texels
# and cut, independently of spax) loads from disk and draws as spax render does.
"$SPAX" convert "$T/btf.spax" "$T/small.btf" >/dev/null || fail "convert the BTF to .btf"
"$PY" "$(dirname "$0")/../tools/btf_resize.py" "$T/small.btf" "$T/big.btf" 256 256 8 || fail "resizing the BTF"
"$SPAX" view "$T/big.btf" -o "$T/vbig" >"$T/log" 2>&1 || fail "spax view of a 256² BTF: $(cat "$T/log")"
echo "256² BTF page: $(head -1 "$T/log")"
SPAX_FRAMES=2 node "$SHOT" "$T/vbig/index.html" "illuminant=A&light=40,100&view=0,0&size=256x256" "$T/page-btf256.png" >"$T/console" 2>&1 || fail "256² BTF page: $(cat "$T/console")"
echo "256² BTF page: $(grep frame: "$T/console")"
"$SPAX" render "$T/big.btf" --illuminant A --light dir:40,100 --view 0,0 --size 256x256 --spp 1 -o "$T/render-btf256.png" --quiet || fail "spax render of the 256² BTF"
"$PY" - "$T" <<'PY' || fail "page against spax render"
import sys, glob, os, numpy as np, OpenImageIO as oiio
def lab(path):
    c = oiio.ImageBuf(path).get_pixels(oiio.FLOAT)[:, :, :3].astype(np.float64)
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    m = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
    xyz = lin @ m.T / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], -1), c
def de00(a, b):  # CIEDE2000 (Sharma, Wu, Dalal 2005)
    L1, a1, b1 = a[..., 0], a[..., 1], a[..., 2]; L2, a2, b2 = b[..., 0], b[..., 1], b[..., 2]
    C1, C2 = np.hypot(a1, b1), np.hypot(a2, b2); Cm = (C1 + C2) / 2
    G = 0.5 * (1 - np.sqrt(Cm ** 7 / (Cm ** 7 + 25.0 ** 7)))
    a1p, a2p = (1 + G) * a1, (1 + G) * a2
    C1p, C2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p, h2p = np.degrees(np.arctan2(b1, a1p)) % 360, np.degrees(np.arctan2(b2, a2p)) % 360
    dLp, dCp = L2 - L1, C2p - C1p
    dh = h2p - h1p; dh = np.where(dh > 180, dh - 360, np.where(dh < -180, dh + 360, dh)); dh = np.where(C1p * C2p == 0, 0, dh)
    dHp = 2 * np.sqrt(C1p * C2p) * np.sin(np.radians(dh / 2))
    Lm, Cmp = (L1 + L2) / 2, (C1p + C2p) / 2
    hs = h1p + h2p
    hm = np.where(C1p * C2p == 0, hs, np.where(np.abs(h1p - h2p) <= 180, hs / 2, np.where(hs < 360, (hs + 360) / 2, (hs - 360) / 2)))
    T = 1 - 0.17 * np.cos(np.radians(hm - 30)) + 0.24 * np.cos(np.radians(2 * hm)) + 0.32 * np.cos(np.radians(3 * hm + 6)) - 0.20 * np.cos(np.radians(4 * hm - 63))
    dth = 30 * np.exp(-((hm - 275) / 25) ** 2); Rc = 2 * np.sqrt(Cmp ** 7 / (Cmp ** 7 + 25.0 ** 7))
    Sl = 1 + 0.015 * (Lm - 50) ** 2 / np.sqrt(20 + (Lm - 50) ** 2); Sc = 1 + 0.045 * Cmp; Sh = 1 + 0.015 * Cmp * T
    Rt = -np.sin(np.radians(2 * dth)) * Rc
    return np.sqrt((dLp / Sl) ** 2 + (dCp / Sc) ** 2 + (dHp / Sh) ** 2 + Rt * (dCp / Sc) * (dHp / Sh))
assert abs(de00(np.array([50.0, 2.6772, -79.7751]), np.array([50.0, 0.0, -82.7485])) - 2.0425) < 1e-4  # Sharma's pair 1
d = sys.argv[1]
for render in sorted(glob.glob(d + "/render-*.png")):
    page = render.replace("/render-", "/page-")
    (la, ca), (lb, cb) = lab(page), lab(render)
    surface = np.any(np.abs(cb - 32 / 255) > 1e-3, -1)  # spax render's background is grey 32
    e = de00(la, lb)[surface]
    print(f"{os.path.basename(page)}: mean ΔE00 {e.mean():.3f}, p99 {np.percentile(e, 99):.2f} over {surface.sum()} pixels")
    # The issue asked for a mean below 0.15; the page's shader finds the ray's own hit on the
    # bilinear surface, so it matches to the 8-bit step nearly everywhere (a few pixels on
    # silhouettes seen obliquely, where the first hit is a different texel).
    assert surface.sum() > 10000 and e.mean() < 0.05 and np.percentile(e, 99) < 0.5, (page, e.mean(), np.percentile(e, 99))
PY
node "$SHOT" "$T/v/index.html" "illuminant=HP1&mode=compare&size=128x96" "$T/compare.png" >"$T/console" 2>&1 || fail "compare mode: $(cat "$T/console")"
"$PY" -c "import sys, OpenImageIO as oiio; s = oiio.ImageInput.open(sys.argv[1]).spec(); assert (s.width, s.height) == (256, 96), (s.width, s.height)" "$T/compare.png" ||
  fail "compare mode is not two panels"

expect_error 2 "already exists" -- "$SPAX" view builtin:tile --resolution 16 -o "$T/v"
expect_error 2 "illuminant" -- "$SPAX" view builtin:tile --resolution 16 --illuminants D65,NOPE -o "$T/x"
expect_error 2 "--btf-components 0: give 1 to 1024" -- "$SPAX" view "$T/btf.spax" --btf-components 0 -o "$T/x"
expect_error 2 "--illuminants 'D65,': an empty name" -- "$SPAX" view builtin:tile --resolution 16 --illuminants D65, -o "$T/x"
SPAX_THREE_JS=/nonexistent/three.min.js expect_error 2 "/nonexistent/three.min.js: three.js .three.min.js. not found" -- "$SPAX" view builtin:tile --resolution 16 -o "$T/x"
[ -e "$T/x" ] && fail "a refused view left $T/x"
finish
