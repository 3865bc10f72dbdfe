#!/usr/bin/env bash
# Whole objects in spax render and spax audit: the built-in objects, a mesh read alike from OBJ,
# PLY and GLB (assimp's own converter writes the latter two), region models, and bad meshes
# (exit 2, the file and element named, nothing written).
. "$(dirname "$0")/lib.bash"
here=$(cd "$(dirname "$0")" && pwd)
fish="$here/../data/meshes/fish.obj"

"$SPAX" render builtin:vase --resolution 128 --illuminant D65 --size 96x96 -o "$T/vase.png" --quiet || fail "render builtin:vase"
"$SPAX" render builtin:vase --resolution 128 --illuminant A --view 120,30 --light dir:150,0 --camera pinhole --distance 300 --size 64x64 -o "$T/below.exr" --quiet \
  || fail "render builtin:vase from below"
"$PY" - "$T/vase.png" "$T/below.exr" <<'PY' || fail "vase images"
import sys, numpy as np, OpenImageIO as oiio
a = oiio.ImageBuf(sys.argv[1]).get_pixels(oiio.FLOAT); assert a.shape == (96, 96, 3), a.shape
# The object covers the middle, the background (display grey) the corners.
assert np.ptp(a[40:56, 40:56]) > 0.05 and np.ptp(a[:4, :4]) < 1e-6
b = oiio.ImageBuf(sys.argv[2]).get_pixels(oiio.FLOAT); assert b[..., 1].max() > 0.01
PY

# One mesh, three files: the same triangles whatever the format (glTF: metres and +y up by its
# specification, so the same numbers need --mesh-units mm --mesh-up z to mean the same).
assimp export "$fish" "$T/fish.ply" >/dev/null 2>&1 || fail "assimp export ply"
assimp export "$fish" "$T/fish.glb" >/dev/null 2>&1 || fail "assimp export glb"
opts=(--illuminant D65 --view 70,-60 --size 80x80 --spp 1 --quiet)
"$SPAX" render "$fish" --mesh-size 60 --mesh-up y "${opts[@]}" -o "$T/obj.exr" || fail "render fish.obj"
"$SPAX" render "$T/fish.ply" --mesh-size 60 --mesh-up y "${opts[@]}" -o "$T/ply.exr" || fail "render fish.ply"
"$SPAX" render "$T/fish.glb" --mesh-size 60 "${opts[@]}" -o "$T/glb.exr" || fail "render fish.glb"
"$PY" - "$T/obj.exr" "$T/ply.exr" "$T/glb.exr" <<'PY' || fail "OBJ, PLY and GLB of one mesh render differently"
import sys, numpy as np, OpenImageIO as oiio
im = [oiio.ImageBuf(p).get_pixels(oiio.FLOAT) for p in sys.argv[1:]]
assert (im[0][..., 1] > 0).sum() > 1000, (im[0][..., 1] > 0).sum()
for other in im[1:]:
    d = np.abs(other - im[0]).max()
    assert d < 1e-4, d
PY
# Region models: the fish has one material ("default"); --assign all=MODEL gives it another model.
"$SPAX" render "$fish" --mesh-size 60 --mesh-up y --assign all=terracotta "${opts[@]}" -o "$T/terracotta.exr" || fail "render --assign"
"$SPAX" audit builtin:vase --resolution 96 --illuminants A,D65 --size 64x64 -o "$T/audit" --quiet || fail "audit builtin:vase"
json_check "$T/audit/audit.json" 'sorted(r["name"] for r in j["illuminants"][0]["regions"])==["body","foot","handle","inside","relief-band","rim"]'
json_check "$T/audit/audit.json" 'j["illuminants"][1]["deltaE00"]["mean"]<j["illuminants"][0]["deltaE00"]["mean"]'

# Bad meshes: one message naming the file and the element, exit 2, nothing written.
printf 'hello\n' > "$T/text.obj"
printf 'v 0 0 0\nv 10 0 0\nv nan 10 0\nf 1 2 3\n' > "$T/nan.obj"
printf 'v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 2 3\nf 1 2 7\n' > "$T/range.obj"
printf 'v 0 0 0\nv 10 0 0\nv 20 0 0\nv 0 10 0\nf 1 2 4\nf 1 2 3\n' > "$T/degenerate.obj"
printf 'v 0 0 0\nv 10 0 0\n' > "$T/nofaces.obj"
printf 'v 0 0 0\nv 10 0 0\nv 0 10 0\nf 1 2 3\n' > "$T/tri.obj"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n10 0 0\n0 10 0\n3 0 1 5\n' > "$T/range.ply"
r=(--illuminant D65 --quiet -o "$T/bad.png")
expect_error 2 "text.obj: not a mesh" -- "$SPAX" render "$T/text.obj" "${r[@]}"
expect_error 2 "nan.obj: vertex 2 has a non-finite position" -- "$SPAX" render "$T/nan.obj" "${r[@]}"
expect_error 2 "range.obj: .*index out of range" -- "$SPAX" render "$T/range.obj" "${r[@]}"
expect_error 2 "range.ply: .*out of range" -- "$SPAX" render "$T/range.ply" "${r[@]}"
expect_error 2 "degenerate.obj: face 1 .* degenerate" -- "$SPAX" render "$T/degenerate.obj" "${r[@]}"
expect_error 2 "nofaces.obj: .*no faces" -- "$SPAX" render "$T/nofaces.obj" "${r[@]}"
expect_error 2 "tri.obj: the mesh is 10000 mm across.*--mesh-units" -- "$SPAX" render "$T/tri.obj" --mesh-units m "${r[@]}"
expect_error 2 "fish.obj: the mesh is .* mm across.*--mesh-size" -- "$SPAX" render "$fish" "${r[@]}"
expect_error 2 "no such mesh file" -- "$SPAX" render "$T/missing.ply" "${r[@]}"
expect_error 2 "has no region 'glaze'.*default" -- "$SPAX" render "$fish" --mesh-size 60 --assign glaze=terracotta "${r[@]}"
expect_error 2 "unknown region model 'gold'" -- "$SPAX" render builtin:vase --assign rim=gold "${r[@]}"
expect_error 2 "--mesh-units applies to objects" -- "$SPAX" render builtin:tile --mesh-units mm "${r[@]}"
expect_error 2 "--mesh-units applies to mesh files" -- "$SPAX" render builtin:vase --mesh-units mm "${r[@]}"
expect_error 2 "inside the bounds" -- "$SPAX" render builtin:vase --light point:0,0,40 "${r[@]}"
[ -e "$T/bad.png" ] && fail "a refused mesh left an output"
finish
