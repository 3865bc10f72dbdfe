#!/usr/bin/env bash
# spax fit-images: a synthetic hemisphere (numpy: Lambert + isotropic Ward GM2010) seen from
# above under 24 lights, as 16-bit linear PNGs; photometric-stereo normals and albedo, and the
# Ward fit's roughness, against the values it was made with; refused input.
. "$(dirname "$0")/lib.bash"

"$PY" - "$T" <<'PY' || fail "making the images"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; n = 64; R = 28.0
kd = np.array([0.30, 0.20, 0.10]); ks = 0.004; alpha = 0.15
yy, xx = np.mgrid[0:n, 0:n]
x = (xx - 31.5) / R; y = (31.5 - yy) / R  # image row 0 at the top, y up
inside = x * x + y * y < 0.85 ** 2
z = np.sqrt(np.clip(1 - x * x - y * y, 0, 1)); N = np.stack([x, y, z], -1)
np.save(f"{d}/normals.npy", N); np.save(f"{d}/inside.npy", inside)
k = np.arange(24) + 0.5; th = np.arccos(1 - k / 24 * (1 - np.cos(np.radians(60)))); ph = np.pi * (3 - np.sqrt(5)) * k
L = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1)
V = np.array([0, 0, 1.0])
lst, dirs = [], []
for i, l in enumerate(L):
    ci = N @ l; co = N @ V; h = l + V; hz = N @ h
    tan2 = (h @ h - hz * hz) / (hz * hz)
    fs = np.exp(-tan2 / alpha ** 2) * (h @ h) / (np.pi * alpha ** 2 * hz ** 4)
    ok = (ci > 0) & (co > 0) & inside
    img = np.where(ok[..., None], kd * ci[..., None] + ks * np.pi * (fs * ci)[..., None], 0.0)
    assert img.max() < 1, img.max()
    px = np.round(img * 65535).astype(np.uint16)
    b = oiio.ImageBuf(oiio.ImageSpec(n, n, 3, oiio.UINT16)); b.set_pixels(oiio.ROI(0, n, 0, n), px); b.write(f"{d}/im{i:02d}.png")
    lst.append(f"im{i:02d}.png"); dirs.append(" ".join(f"{v:.9f}" for v in l))
open(f"{d}/list.txt", "w").write("# 24 lights\n" + "\n".join(lst) + "\n")
open(f"{d}/dirs.txt", "w").write("\n".join(dirs) + "\n")
open(f"{d}/rgb.txt", "w").write("\n".join("1 1 1" for _ in lst) + "\n")
m = np.ascontiguousarray((inside * 255).astype(np.uint8)[..., None]); b = oiio.ImageBuf(oiio.ImageSpec(n, n, 1, oiio.UINT8)); b.set_pixels(oiio.ROI(0, n, 0, n), m); b.write(f"{d}/mask.png")
PY

"$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" --intensities "$T/rgb.txt" --mask "$T/mask.png" --model lambert \
  -o "$T/lambert.spax" --normals-out "$T/n.exr" >"$T/log" 2>&1 || fail "fit-images lambert: $(cat "$T/log")"
"$PY" - "$T" <<'PY' || fail "photometric-stereo normals and albedo"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
N = np.load(f"{d}/normals.npy"); inside = np.load(f"{d}/inside.npy")
b = oiio.ImageBuf(f"{d}/n.exr"); names = list(b.spec().channelnames); px = b.get_pixels(oiio.FLOAT)
n = px[:, :, [names.index(c) for c in ("normal.x", "normal.y", "normal.z")]]
err = np.degrees(np.arccos(np.clip((n * N).sum(-1), -1, 1)))[inside]
assert np.median(err) < 0.5, np.median(err)
for c, kd in zip("RGB", (0.30, 0.20, 0.10)):
    a = px[:, :, names.index("albedo." + c)][inside]
    assert abs(np.median(a) / kd - 1) < 0.01, (c, np.median(a))
PY
# The same images as float EXRs (read through OpenImageIO, as stored): the same normals.
"$PY" - "$T" <<'PY' || fail "writing the EXR images"
import sys, OpenImageIO as oiio
d = sys.argv[1]; names = [l.strip() for l in open(f"{d}/list.txt") if l.strip() and not l.startswith("#")]
for n in names:
    px = oiio.ImageBuf(f"{d}/{n}").get_pixels(oiio.FLOAT)
    b = oiio.ImageBuf(oiio.ImageSpec(px.shape[1], px.shape[0], 3, oiio.FLOAT)); b.set_pixels(oiio.ROI(), px); assert b.write(f"{d}/{n}.exr")
open(f"{d}/list_exr.txt", "w").write("".join(n + ".exr\n" for n in names))
PY
"$SPAX" fit-images --images "$T/list_exr.txt" --lights "$T/dirs.txt" --intensities "$T/rgb.txt" --mask "$T/mask.png" --model lambert \
  -o "$T/lambert_exr.spax" --normals-out "$T/n_exr.exr" --quiet || fail "fit-images of EXR images"
"$PY" - "$T/n.exr" "$T/n_exr.exr" <<'PY' || fail "EXR images give other normals than the PNGs they hold"
import sys, numpy as np, OpenImageIO as oiio
a = oiio.ImageBuf(sys.argv[1]).get_pixels(oiio.FLOAT); b = oiio.ImageBuf(sys.argv[2]).get_pixels(oiio.FLOAT)
assert a.shape == b.shape and np.abs(a - b).max() < 1e-5, np.abs(a - b).max()
PY
# A bracket per light (three exposures 4× apart, clipped where bright, 8-bit linear PNGs with
# their times): merged as spax hdr merge does (linear response, as --response linear), the same
# normals as the 16-bit images within 0.5°.
"$PY" - "$T" <<'PY' || fail "writing the brackets"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; names = [l.strip() for l in open(f"{d}/list.txt") if l.strip() and not l.startswith("#")]
lines = []
for n in names:
    px = oiio.ImageBuf(f"{d}/{n}").get_pixels(oiio.FLOAT)
    words = []
    for k, t in enumerate((0.25, 1.0, 4.0)):
        v = np.clip(np.round(px * 2 * t * 255), 0, 255).astype(np.uint16) * 257  # 8-bit levels in 16-bit files, clipped at the top
        b = oiio.ImageBuf(oiio.ImageSpec(px.shape[1], px.shape[0], 3, oiio.UINT16)); b.set_pixels(oiio.ROI(), v); assert b.write(f"{d}/b{k}_{n}")
        words.append(f"b{k}_{n}@{t}")
    lines.append(" ".join(words))
open(f"{d}/list_brackets.txt", "w").write("\n".join(lines) + "\n")
PY
"$SPAX" fit-images --images "$T/list_brackets.txt" --lights "$T/dirs.txt" --mask "$T/mask.png" --model lambert -o "$T/br.spax" --normals-out "$T/n_br.exr" --quiet \
  || fail "fit-images of a bracket per light"
"$PY" - "$T/n.exr" "$T/n_br.exr" "$T" <<'PY' || fail "brackets give other normals than the single images"
import sys, numpy as np, OpenImageIO as oiio
inside = np.load(f"{sys.argv[3]}/inside.npy")
def normals(p):
    b = oiio.ImageBuf(p); names = list(b.spec().channelnames); px = b.get_pixels(oiio.FLOAT)
    return np.stack([px[:, :, names.index(c)] for c in ("normal.x", "normal.y", "normal.z")], -1)
e = np.degrees(np.arccos(np.clip((normals(sys.argv[1]) * normals(sys.argv[2])).sum(-1), -1, 1)))[inside]
assert np.median(e) < 0.5, np.median(e)
PY
printf 'im00.png@0.1 im01.png\n' >"$T/list_bad.txt"
expect_error 2 "list_bad.txt:1: give every exposure of the bracket its time" -- "$SPAX" fit-images --images "$T/list_bad.txt" --lights "$T/dirs.txt" -o "$T/x.spax"
expect_error 2 "im00.png.exr: a floating-point image is high dynamic range already" -- "$SPAX" hdr merge "$T/im00.png.exr" "$T/im01.png.exr" --exposure-times 1 2 -o "$T/x.exr"
"$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" --mask "$T/mask.png" --model ward-gm -o "$T/ward.spax" --quiet || fail "fit-images ward-gm"
"$SPAX" convert "$T/ward.spax" "$T/maps" || fail "convert to EXR maps"
"$PY" - "$T" <<'PY' || fail "Ward roughness"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
inside = np.load(f"{d}/inside.npy")[::-1]  # texel rows run up, image rows down
b = oiio.ImageBuf(f"{d}/maps/alpha.exr"); names = list(b.spec().channelnames); px = b.get_pixels(oiio.FLOAT)
ax, ay = px[:, :, names.index("alpha_x")][inside], px[:, :, names.index("alpha_y")][inside]
assert abs(np.median(ax) / 0.15 - 1) < 0.05 and abs(np.median(ay) / 0.15 - 1) < 0.05, (np.median(ax), np.median(ay))
# Outside the mask there is no object: black and flagged 3, not filled from the nearest pixel.
mask = oiio.ImageBuf(f"{d}/mask.png").get_pixels(oiio.FLOAT)[::-1, :, 0] > 0
kd = oiio.ImageBuf(f"{d}/maps/kd.exr").get_pixels(oiio.FLOAT)
b = oiio.ImageBuf(f"{d}/maps/auxiliary.exr"); flag = b.get_pixels(oiio.FLOAT)[:, :, list(b.spec().channelnames).index("fit_flag")]
assert (~mask).any() and np.abs(kd[~mask]).max() == 0 and (flag[~mask] == 3).all() and (flag[mask] != 3).all()
assert kd[mask][:, :3].min() > 0
PY
"$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" --model blinn-phong -o "$T/bp.spax" --quiet || fail "fit-images blinn-phong"
expect_error 2 "glTF takes Lambert \+ Ward SVBRDFs only; this material.s .dichromatic-blinn-phong. representation would be lost" -- "$SPAX" export "$T/bp.spax" --to gltf -o "$T/bp-gltf"
[ -e "$T/bp-gltf" ] && fail "a refused export left $T/bp-gltf"
"$SPAX" export "$T/bp.spax" --to gltf --approximate -o "$T/bp-gltf" --quiet || fail "export --approximate of the blinn-phong fit"
json_check "$T/bp-gltf/material.gltf" 'j["asset"]["extras"]["spax"]["approximated_from"].startswith("dichromatic-blinn-phong (Ward alpha = sqrt(2 / (Ke + 2))")'
"$SPAX" view "$T/bp.spax" -o "$T/bp-view" --quiet || fail "view of the blinn-phong fit"
grep -q '"variant":3' "$T/bp-view/material.js" || fail "the page does not draw the blinn-phong fit as itself"
expect_error 2 "--approximate: spax view shows a dichromatic material exactly" -- "$SPAX" view "$T/bp.spax" --approximate -o "$T/bp-view2"
[ ! -e "$T/bp-view2" ] || fail "a refused view left its folder"

# Refused input.
head -n 5 "$T/dirs.txt" >"$T/short.txt"
expect_error 2 "5 directions for 24 images" -- "$SPAX" fit-images --images "$T/list.txt" --lights "$T/short.txt" -o "$T/x.spax"
sed '3s/.*/0.1 zero 0.9/' "$T/dirs.txt" >"$T/bad.txt"
expect_error 2 "bad.txt:3: 'zero' is not a finite number" -- "$SPAX" fit-images --images "$T/list.txt" --lights "$T/bad.txt" -o "$T/x.spax"
sed '2s/.*/0 0 -1/' "$T/dirs.txt" >"$T/below.txt"
expect_error 2 "below.txt: direction 2 .for im01.png. is below the horizon" -- "$SPAX" fit-images --images "$T/list.txt" --lights "$T/below.txt" -o "$T/x.spax"
printf 'im00.png\nmissing.png\nim02.png\n' >"$T/missing.txt"
head -n 3 "$T/dirs.txt" >"$T/three.txt"
expect_error 2 "missing.png" -- "$SPAX" fit-images --images "$T/missing.txt" --lights "$T/three.txt" -o "$T/x.spax"
expect_error 2 "--fresnel applies to the Ward models, not lambert" -- "$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" --model lambert --fresnel schlick -o "$T/x.spax"
[ ! -e "$T/x.spax" ] || fail "a refused fit left x.spax behind"
ls "$T" | grep -q tmp- && fail "temporary files left behind"
finish
