#!/usr/bin/env bash
# spax lights: rendered mirror spheres (tests/cli/dome_sphere.py) with known lights, seen
# orthographically and through a pinhole, with a second reflection in every image; the
# directions from the sphere's mask within 0.2°, from its silhouette alone within 0.5°; a matte
# card's intensities within 0.5 %; the directions drive fit-images; refused input.
. "$(dirname "$0")/lib.bash"
HERE=$(dirname "$0")
"$PY" "$HERE/dome_sphere.py" mirror "$T/ortho" --second || fail "rendering the orthographic mirror sphere"
"$PY" "$HERE/dome_sphere.py" mirror "$T/pinhole" --pinhole 300 || fail "rendering the pinhole mirror sphere"

angles() {  # angles ESTIMATED TRUE MAX: every direction within MAX degrees
  "$PY" - "$1" "$2" "$3" <<'PY'
import sys, numpy as np
def rows(p): return np.array([[float(v) for v in l.split("#")[0].split()] for l in open(p) if l.split("#")[0].strip()])
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert a.shape == b.shape, (a.shape, b.shape)
e = np.degrees(np.arccos(np.clip((a * b).sum(1) / np.linalg.norm(a, axis=1) / np.linalg.norm(b, axis=1), -1, 1)))
assert e.max() < float(sys.argv[3]), e
PY
}
"$SPAX" lights --sphere "$T/ortho/list.txt" --mask "$T/ortho/mask.png" --white "$T/ortho/white_mask.png" --intensities-out "$T/sub/rgb.txt" \
  -o "$T/sub/dirs.txt" >"$T/log" 2>&1 || fail "spax lights, orthographic: $(cat "$T/log")"
angles "$T/sub/dirs.txt" "$T/ortho/true_dirs.txt" 0.2 || fail "orthographic directions from the mask"
grep -q "dimmer blob left out" "$T/sub/dirs.txt" || fail "the second reflection is not reported as left out"
"$PY" - "$T/sub/rgb.txt" "$T/ortho/true_intensities.txt" <<'PY' || fail "the white card's intensities"
import sys, numpy as np
a = np.array([float(l.split("#")[0]) for l in open(sys.argv[1]) if l.split("#")[0].strip()]); b = np.loadtxt(sys.argv[2])
assert np.abs(a / b - 1).max() < 0.005, a / b
PY
# The target photographed on its own under the same lights (here: the same images listed again).
cp "$T/ortho/list.txt" "$T/ortho/white_list.txt"
"$SPAX" lights --sphere "$T/ortho/list.txt" --mask "$T/ortho/mask.png" --white "$T/ortho/white_mask.png" --white-images "$T/ortho/white_list.txt" \
  --intensities-out "$T/rgb2.txt" -o "$T/dirs2.txt" --quiet || fail "spax lights --white-images"
cmp -s <(grep -v '^#' "$T/sub/rgb.txt") <(grep -v '^#' "$T/rgb2.txt") || fail "--white-images gives other intensities than the same images in --sphere"
head -n 3 "$T/ortho/list.txt" >"$T/ortho/white_short.txt"
expect_error 2 "white_short.txt: 3 images for the 12 lights" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --mask "$T/ortho/mask.png" \
  --white "$T/ortho/white_mask.png" --white-images "$T/ortho/white_short.txt" --intensities-out "$T/bad_i.txt" -o "$T/bad.txt"
"$SPAX" lights --sphere "$T/pinhole/list.txt" --mask "$T/pinhole/mask.png" --camera pinhole:300 -o "$T/p.txt" --quiet || fail "spax lights, pinhole"
angles "$T/p.txt" "$T/pinhole/true_dirs.txt" 0.2 || fail "pinhole directions from the mask"
"$SPAX" lights --sphere "$T/ortho/list.txt" -o "$T/o_sil.txt" --quiet || fail "spax lights without a mask"
angles "$T/o_sil.txt" "$T/ortho/true_dirs.txt" 0.5 || fail "orthographic directions from the silhouette"
"$SPAX" lights --sphere "$T/pinhole/list.txt" --camera pinhole:300 -o "$T/p_sil.txt" --quiet || fail "spax lights without a mask, pinhole"
angles "$T/p_sil.txt" "$T/pinhole/true_dirs.txt" 0.5 || fail "pinhole directions from the silhouette"
# The directions file is what fit-images reads (its # comments included).
"$SPAX" fit-images --images "$T/ortho/list.txt" --lights "$T/sub/dirs.txt" --model lambert -o "$T/m.spax" --quiet || fail "fit-images with spax lights' directions"

# Refused input: one message naming the file, exit 2, nothing written.
"$PY" - "$T" <<'PY' || fail "making bad masks"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
def save(name, a):
    b = oiio.ImageBuf(oiio.ImageSpec(a.shape[1], a.shape[0], 1, oiio.UINT8)); b.set_pixels(oiio.ROI(), np.ascontiguousarray((a * 255).astype(np.uint8)[..., None])); b.write(f"{d}/{name}")
sq = np.zeros((160, 200)); sq[30:130, 50:150] = 1; save("square.png", sq)
save("small.png", np.zeros((100, 100)))
dark = np.zeros((160, 200)); save("dark.png", dark)
PY
expect_error 2 "square.png: the sphere mask is not a disc" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --mask "$T/square.png" -o "$T/bad.txt"
expect_error 2 "small.png: the mask is 100x100, the images 200x160" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --mask "$T/small.png" -o "$T/bad.txt"
cp "$T/ortho/list.txt" "$T/ortho/list_dark.txt"; cp "$T/dark.png" "$T/ortho/dark.png"; echo dark.png >>"$T/ortho/list_dark.txt"
expect_error 2 "dark.png: no highlight on the sphere" -- "$SPAX" lights --sphere "$T/ortho/list_dark.txt" --mask "$T/ortho/mask.png" -o "$T/bad.txt"
expect_error 2 "pinhole:F_PX" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --camera pinhole:-3 -o "$T/bad.txt"
expect_error 2 "pinhole:F_PX" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --camera pinhole:abc -o "$T/bad.txt"
expect_error 2 "'300abc' is not a finite number" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --camera pinhole:300abc -o "$T/bad.txt"
expect_error 2 "expected ortho, pinhole:F_PX" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --camera fisheye -o "$T/bad.txt"
expect_error 2 "--white and --intensities-out go together" -- "$SPAX" lights --sphere "$T/ortho/list.txt" --white "$T/ortho/white_mask.png" -o "$T/bad.txt"
[ -e "$T/bad.txt" ] && fail "a refused spax lights left its output"
grep -v "^#" "$T/sub/dirs.txt" | head -n 5 >"$T/five.txt"
expect_error 2 "5 directions for 12 images" -- "$SPAX" fit-images --images "$T/ortho/list.txt" --lights "$T/five.txt" -o "$T/bad.spax"
sed '3s/^\([^ ]*\) \([^ ]*\) \([^ ]*\)/\1 \2 -0.2/' "$T/sub/dirs.txt" >"$T/below.txt"
expect_error 2 "below.txt: direction 1 .for light00.png. is below the horizon" -- "$SPAX" fit-images --images "$T/ortho/list.txt" --lights "$T/below.txt" -o "$T/bad.spax"
[ -e "$T/bad.spax" ] && fail "a refused fit-images left its output"
finish
