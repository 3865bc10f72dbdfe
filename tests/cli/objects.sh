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

# A measured reflectance on a region: a flat 0.4 on the sphere's Lambertian model gives half of
# matte-white's 0.8, pixel for pixel.
printf 'wavelength_nm,grey40\n380,0.4\n780,0.4\n' > "$T/grey40.csv"
"$SPAX" render builtin:sphere --resolution 64 --assign all=matte-white --illuminant D65 --size 48x48 --spp 1 -o "$T/white.exr" --quiet || fail "render matte-white"
"$SPAX" render builtin:sphere --resolution 64 --assign "all=matte-white:$T/grey40.csv#grey40" --illuminant D65 --size 48x48 --spp 1 -o "$T/grey.exr" --quiet \
  || fail "render --assign MODEL:SPECTRUM"
"$PY" - "$T/white.exr" "$T/grey.exr" <<'PY' || fail "a measured reflectance on a region"
import sys, numpy as np, OpenImageIO as oiio
w, g = (oiio.ImageBuf(p).get_pixels(oiio.FLOAT)[..., 1] for p in sys.argv[1:])
lit = w > 0.05
assert lit.sum() > 300 and np.allclose(g[lit] / w[lit], 0.5, atol=1e-5), (lit.sum(), (g[lit] / w[lit]).min(), (g[lit] / w[lit]).max())
PY
expect_error 2 "builtin:vase is a whole object; this command takes a flat material" -- "$SPAX" view builtin:vase -o "$T/view"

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

# The virtual scanner on objects: a small dome capture of the vase, checked, with its truth.
"$SPAX" simulate --device builtin:dome --material builtin:vase --material-resolution 96 --resolution 48 --cameras 4 --exposures 1 \
  --projector 64x48 --projector-positions 2 --quiet -o "$T/dome" || fail "simulate builtin:dome"
"$SPAX" capture check "$T/dome" >"$T/check" || fail "capture check of the dome capture: $(cat "$T/check")"
grep -q "builtin:dome, 4 cameras" "$T/check" || fail "capture check: $(cat "$T/check")"
assimp info "$T/dome/truth/mesh.ply" >"$T/info" 2>&1 || fail "assimp cannot read the true mesh"
"$PY" - "$T/dome" "$T/info" <<'PY' || fail "dome capture"
import sys, json, re, xml.etree.ElementTree as ET, numpy as np, OpenImageIO as oiio
d = sys.argv[1]
m = ET.parse(d + "/manifest.xml").getroot()
assert m.get("device") == "builtin:dome" and m.get("holder_mm") == "0" and m.get("truth") == "truth/mesh.ply", m.attrib
p = m.find("projector"); assert len(p.findall("position")) == 1
frames = m.findall("frame")
assert any(f.get("projector_position") == "1" for f in frames)
assert len(frames) == 4 * (4 + 2 * 26 + 2), len(frames)  # 4 flashes, 2 positions × 26 patterns (64 × 48: 2 (6 + 6) + 2), 2 dark
r = json.load(open(d + "/truth/regions.json"))
assert [x["name"] for x in r["regions"]] == ["foot", "body", "relief-band", "rim", "inside", "handle"]
assert r["regions"][3]["alpha_x"] < r["regions"][3]["alpha_y"]  # the brushed rim
info = open(sys.argv[2]).read()
faces = int(re.search(r"Faces:\s+(\d+)", info).group(1)); assert faces > 10000, faces
# The zenith camera under its own flash: the object bright in the middle, the dome dark around.
inp = oiio.ImageInput.open(d + "/cam0.tif"); a = inp.read_image(oiio.UINT16)[..., 0].astype(float)
assert a[20:28, 20:28].mean() > 400 and a[:4, :4].mean() < 90, (a[20:28, 20:28].mean(), a[:4, :4].mean())
PY
"$SPAX" simulate --device builtin:tac7 --material builtin:sphere --material-resolution 64 --resolution 32 --white-leds 2 --filtered-leds 0 \
  --projector off --turntable-steps 1 --quiet -o "$T/tac7sphere" || fail "simulate an object on builtin:tac7"
[ -s "$T/tac7sphere/truth/mesh.ply" ] || fail "no true mesh"
expect_error 2 "fish.obj: .* does not fit the dome's volume" -- "$SPAX" simulate --device builtin:dome --material "$fish" --mesh-size 300 -o "$T/big"
expect_error 2 "has no holder for a flat sample" -- "$SPAX" simulate --device builtin:dome --material builtin:tile -o "$T/flat"
expect_error 2 "--cameras does not apply to builtin:tac7" -- "$SPAX" simulate --device builtin:tac7 --material builtin:vase --cameras 5 -o "$T/x"
expect_error 2 "--turntable-steps does not apply to builtin:dome" -- "$SPAX" simulate --device builtin:dome --material builtin:vase --turntable-steps 2 -o "$T/x"
"$SPAX" simulate --device builtin:rotlite --material builtin:vase --material-resolution 96 --resolution 40 --turntable-steps 2 --arm-leds 2 \
  --arm-angles 2 --exposures 1 --projector 64x48 --quiet -o "$T/rotlite" || fail "simulate builtin:rotlite"
"$SPAX" capture check "$T/rotlite" >"$T/check" || fail "capture check of the rotlite capture: $(cat "$T/check")"
grep -q "builtin:rotlite, 2 cameras, 2 turntable steps, 4 lights" "$T/check" || fail "rotlite capture: $(cat "$T/check")"
expect_error 2 "does not fit the rig's volume, 120 mm across" -- "$SPAX" simulate --device builtin:rotlite --material "$fish" --mesh-size 130 -o "$T/big"
# A whole object's geometry: every (camera, projector position) decoded into one cloud, against
# the true mesh (96² cameras, 1.8 mm a pixel at the object: the cloud's error is a fraction of that).
"$SPAX" simulate --device builtin:dome --material builtin:vase --material-resolution 128 --resolution 96 --cameras 6 --exposures 1 \
  --projector 128x96 --projector-positions 3 --quiet -o "$T/dgeo" || fail "simulate for geometry"
"$SPAX" geometry "$T/dgeo" -o "$T/dmesh.ply" --points "$T/dgeo.ply" --report "$T/dgeo.json" --atlas "$T/datlas.png" --quiet || fail "geometry of an object capture"
json_check "$T/dgeo.json" 'j["points"] > 5000 and len(j["views"]) == 18 and {v["projector_position"] for v in j["views"]} == {0, 1, 2}'
json_check "$T/dgeo.json" 'j["truth"]["accuracy"]["mean_mm"] < 0.6 and j["truth"]["accuracy"]["median_mm"] < 0.45 and j["truth"]["completeness"]["median_mm"] < 1.5'
json_check "$T/dgeo.json" 'j["truth"]["measurable_area_mm2"] <= j["truth"]["seen_area_mm2"] < j["truth"]["area_mm2"] and j["truth"]["median_normal_deg"] < 20'
# Watertight (the base closed on the plane the object stands on, flagged unseen), and an atlas:
# no texel on two charts, the used texels covering the surface at the camera's pitch.
json_check "$T/dgeo.json" 'j["mesh"]["closed"] and j["mesh"]["base_points"] > 0 and j["mesh"]["unseen_vertices"] > 0'
json_check "$T/dgeo.json" 'j["atlas"]["overlapping_texels"] == 0 and j["atlas"]["l2_stretch"] < 1.15 and j["atlas"]["utilisation"] > 0.3 and 1.5 < j["atlas"]["pitch_mm"] < 2.5'
json_check "$T/dgeo.json" 'abs(j["atlas"]["texels"] * j["atlas"]["pitch_mm"] ** 2 / j["mesh"]["area_mm2"] - 1) < 0.1'
head -c 400 "$T/dmesh.ply" | grep -q "property float s" || fail "the mesh has no UVs"
"$PY" -c "import sys, OpenImageIO as oiio; s = oiio.ImageInput.open(sys.argv[1]).spec(); assert s.width > 10 and s.nchannels == 3" "$T/datlas.png" || fail "no atlas image"
head -c 200 "$T/dgeo.ply" | grep -q "property float nx" || fail "the cloud has no normals"
# The Poisson mesh is closer to the truth than the cloud it comes from (a surface through many
# points averages their noise), and assimp reads it.
json_check "$T/dgeo.json" 'j["mesh"]["faces"] > 10000 and j["mesh_truth"]["accuracy"]["mean_mm"] < 0.3 and j["mesh_truth"]["completeness"]["median_mm"] < 0.4'
json_check "$T/dgeo.json" 'j["mesh_truth"]["accuracy"]["mean_mm"] < j["truth"]["accuracy"]["mean_mm"] and j["mesh_truth"]["median_normal_deg"] < 20'
assimp info "$T/dmesh.ply" >"$T/info" 2>&1 || fail "assimp cannot read the Poisson mesh"
# An exact device: the adjustment to the structured light finds nothing better, so the manifest's
# geometry is kept (adjusting would only drift along what the data cannot see).
json_check "$T/dgeo.json" 'j["device_adjustment"]["kept_nominal"] and j["device_adjustment"]["reprojection_rms_px"]["nominal"] < 0.2'
# A device built to the demo's tolerances (2 mm, 1°, 1 %) with nothing of known size in view: the
# manifest's geometry misses by so much that a projector position's rays meet no camera's, and the
# adjustment to its own structured light recovers it (against the truth: closer than the nominal
# device in rotation, the shape to a fraction of a camera pixel once the gauge is taken out).
"$SPAX" simulate --device builtin:dome --material builtin:vase --material-resolution 128 --resolution 96 --cameras 6 --exposures 1 \
  --projector 128x96 --projector-positions 3 --device-tolerance 2,1 --quiet -o "$T/dtol" || fail "simulate a device built to tolerances"
expect_error 2 "projector position [0-9]: its rays met a camera's at [0-9]* points" -- "$SPAX" geometry "$T/dtol" --no-calibrate -o "$T/m0.ply"
"$SPAX" geometry "$T/dtol" -o "$T/tmesh.ply" --report "$T/dtol.json" --quiet || fail "geometry of a device built to tolerances"
json_check "$T/dtol.json" 'not j["device_adjustment"]["kept_nominal"] and j["device_adjustment"]["reprojection_rms_px"]["adjusted"] < 0.1 < 1 < j["device_adjustment"]["reprojection_rms_px"]["nominal"]'
json_check "$T/dtol.json" 'j["device_adjustment"]["against_truth"]["camera_rotation_deg_max"] < 0.5 * j["device_adjustment"]["nominal_against_truth"]["camera_rotation_deg_max"]'
json_check "$T/dtol.json" 'j["device_adjustment"]["multi_camera_points"] > 1000 and j["mesh"]["closed"] and j["mesh_truth"]["accuracy_aligned"]["mean_mm"] < 0.25'
json_check "$T/dtol.json" 'j["mesh_truth"]["accuracy_aligned"]["mean_mm"] <= j["mesh_truth"]["accuracy"]["mean_mm"] and abs(j["mesh_truth"]["aligned"]["scale"] - 1) < 0.01'
# A Rotlite built to tolerances, no markers in view: the stereo head adjusted to its own light,
# then the turntable's axis and angles to the steps' clouds (ICP) and the holder plane put on
# the turntable's top; the steps then fit each other far better and the shape (aligned) is close.
"$SPAX" simulate --device builtin:rotlite --material builtin:vase --material-resolution 96 --resolution 80 --turntable-steps 4 --arm-leds 2 \
  --arm-angles 2 --exposures 1 --device-tolerance 2,1 --quiet -o "$T/rtol" || fail "simulate a Rotlite built to tolerances"
expect_error 2 "no camera ray met its projector ray within 1 mm" -- "$SPAX" geometry "$T/rtol" --no-calibrate -o "$T/m0.ply"
"$SPAX" geometry "$T/rtol" -o "$T/rmesh.ply" --report "$T/rtol.json" --quiet || fail "geometry of a Rotlite built to tolerances"
json_check "$T/rtol.json" 'not j["turntable_alignment"]["kept_nominal"] and j["turntable_alignment"]["misfit_mm"]["aligned"] < 0.6 * j["turntable_alignment"]["misfit_mm"]["nominal"]'
json_check "$T/rtol.json" 'j["turntable_alignment"]["support_points"] > 1000 and j["mesh_truth"]["accuracy_aligned"]["mean_mm"] < 0.3'
# Views that do not overlap: cameras 0-2 lit only from position 0, 3-5 only from 1 and 2.
cp -r "$T/dgeo" "$T/dapart"
"$PY" - "$T/dapart/manifest.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
tree = ET.parse(sys.argv[1]); root = tree.getroot()
for f in list(root.iter("frame")):
    if int(f.get("pattern", "-1")) < 0: continue
    first = f.get("camera") in ("cam0", "cam1", "cam2"); position = int(f.get("projector_position", "0"))
    if first != (position == 0): root.find("frames").remove(f) if root.find("frames") is not None else root.remove(f)
tree.write(sys.argv[1])
PY
expect_error 2 "the views do not overlap: 2 groups of cameras and projector positions" -- "$SPAX" geometry "$T/dapart" -o "$T/m0.ply"
[ -e "$T/m0.ply" ] && fail "a refused geometry left an output"
expect_error 2 "a mesh budget of at least 100 triangles" -- "$SPAX" geometry "$T/dgeo" -o "$T/m0.ply" --triangles 0
expect_error 2 "give -o MESH.ply or --points CLOUD.ply" -- "$SPAX" geometry "$T/dgeo"
expect_error 2 "--extent applies to a flat sample" -- "$SPAX" geometry "$T/dgeo" -o "$T/m0.ply" --extent 40
expect_error 2 "--pitch 0: an atlas texel of 0.01 to 10 mm" -- "$SPAX" geometry "$T/dgeo" -o "$T/m0.ply" --pitch 0
expect_error 2 "--atlas: the atlas is the mesh's" -- "$SPAX" geometry "$T/dgeo" --points "$T/m0.ply" --atlas "$T/m0.png"
[ -e "$T/m0.png" ] && fail "a refused geometry left an atlas"
# A projector position whose pose is not where it stood: no ray of it meets a camera's.
cp -r "$T/dgeo" "$T/dmoved"
"$PY" - "$T/dmoved/manifest.xml" <<'PY'
import sys, xml.etree.ElementTree as ET
tree = ET.parse(sys.argv[1]); pose = tree.getroot().find("projector").findall("position")[1].find("pose")
x, y, z = map(float, pose.get("t_mm").split()); pose.set("t_mm", f"{x} {y + 200} {z}"); tree.write(sys.argv[1])
PY
expect_error 2 "projector position 2: its structured light puts it [0-9.]+ mm and" -- "$SPAX" geometry "$T/dmoved" -o "$T/m0.ply" --report "$T/m0.json"
[ -e "$T/m0.ply" ] || [ -e "$T/m0.json" ] && fail "a refused geometry left an output"
expect_error 2 "projector position 2: its rays met a camera's at [0-9]* points" -- "$SPAX" geometry "$T/dmoved" --no-calibrate -o "$T/m0.ply" --report "$T/m0.json"
[ -e "$T/m0.ply" ] || [ -e "$T/m0.json" ] && fail "a refused geometry left an output"
[ -e "$T/m0.ply" ] && fail "a refused geometry left an output"
[ -e "$T/big" ] || [ -e "$T/flat" ] || [ -e "$T/x" ] && fail "a refused simulation left an output"
# A whole object scanned: its shape as spax geometry measures it, its appearance fitted on the
# atlas's texels from samples whose visibility the mesh decides, stored with the mesh (.spax 1.1).
"$SPAX" simulate --device builtin:dome --material builtin:vase --material-resolution 128 --resolution 96 --cameras 10 --exposures 2 --filters 3 \
  --projector 128x96 --projector-positions 3 --quiet -o "$T/dscan" || fail "simulate an object to scan"
grep -q 'white_e_per_s="2e+06"' "$T/dscan/manifest.xml" || fail "the dome's manifest has no radiometric calibration (white_e_per_s)"
"$SPAX" scan "$T/dscan" -o "$T/vase.spax" --report "$T/vscan.json" --quiet || fail "scan of an object"
json_check "$T/vscan.json" 'j["object"]["mesh"]["closed"] and j["object"]["surface_texels"] > 1000 and len(j["bands"]) == 4 and j["bands"][0] == "white"'
# Ten cameras at 96² leave much unseen: the foot's underside, the inside, the texels next to the
# handle and those only grazing views reach (0.59 of the surface here; 0.30 with the dome's
# default 15 cameras at 160²).
json_check "$T/vscan.json" 'j["object"]["unseen_surface_texels"] < 0.7 * j["object"]["surface_texels"] and j["fit"]["fitted"] > 0.3 * j["object"]["surface_texels"]'
json_check "$T/vscan.json" 'j["fit"]["median_rel_residual"] < 0.15 and j["width"] == j["object"]["atlas"]["width"]'
"$SPAX" info "$T/vase.spax" --json >"$T/vinfo.json" || fail "spax info of an object"
json_check "$T/vinfo.json" 'j["version"] == "1.1" and int(j["mesh"]["faces"]) > 10000'
# The scan renders where the truth does (each framed by its own box) and about as bright (Y of
# the pixels both cover, median ratio), and the spec's own reader finds a mesh that fits its maps.
"$SPAX" render "$T/vase.spax" --illuminant D65 --size 128x128 --spp 1 -o "$T/vscan.exr" --quiet || fail "render a scanned object"
"$SPAX" render builtin:vase --resolution 128 --illuminant D65 --size 128x128 --spp 1 -o "$T/vtruth.exr" --quiet || fail "render the true vase"
"$PY" - "$T/vscan.exr" "$T/vtruth.exr" "$T/vase.spax" "$(dirname "$0")/../format_spec" <<'PY' || fail "the scanned vase"
import sys, numpy as np, OpenImageIO as oiio
scan, truth = (oiio.ImageBuf(p).get_pixels(oiio.FLOAT)[..., 1] for p in sys.argv[1:3])
a, b = scan > 0, truth > 0
iou = (a & b).sum() / (a | b).sum(); assert iou > 0.75, iou
both = a & b
ratio = np.median(scan[both] / truth[both]); assert abs(ratio - 1) < 0.35, ratio
sys.path.insert(0, sys.argv[4])
from spec_reader import read_spax
root, maps = read_spax(sys.argv[3])
mesh = root.find("material").find("mesh")
n, f = int(mesh.get("vertices")), int(mesh.get("faces"))
faces = maps[mesh.get("indices")].reshape(-1, 3)[:f]; uv = maps[mesh.get("uvs")].reshape(-1, 2)[:n]
normals = maps[mesh.get("normals")].reshape(-1, 3)[:n]; tangents = maps[mesh.get("tangents")].reshape(-1, 3)[:n]
assert faces.max() < n and uv.min() >= 0 and uv.max() <= 1, (faces.max(), n)
assert np.abs(np.linalg.norm(normals, axis=1) - 1).max() < 1e-4 and np.abs((normals * tangents).sum(1)).max() < 1e-4
assert maps["kd"].shape[:2] == maps["height"].shape[:2] and not maps["height"].any()
PY
# Exported with its mesh to glTF (the Khronos validator finds nothing; positions are the .spax
# mesh's in metres, Y up; UVs its texels' centres in the images, v down; the same faces).
"$SPAX" export "$T/vase.spax" --to gltf -o "$T/vgltf" --quiet || fail "export a scanned object to glTF"
node "$(dirname "$0")/../tools/validate_gltf.mjs" "$T/vgltf/material.gltf" >"$T/val" 2>&1 || fail "gltf-validator: $(cat "$T/val")"
grep -q ": 0 errors, 0 warnings" "$T/val" || fail "gltf-validator on the object: $(cat "$T/val")"
"$PY" - "$T/vgltf" "$T/vase.spax" "$(dirname "$0")/../format_spec" <<'PY' || fail "the object's glTF mesh"
import sys, json, numpy as np
sys.path.insert(0, sys.argv[3])
from spec_reader import read_spax
g = json.load(open(sys.argv[1] + "/material.gltf")); b = open(sys.argv[1] + "/material.bin", "rb").read()
def accessor(i, width):
    a = g["accessors"][i]; v = g["bufferViews"][a["bufferView"]]
    dtype = np.float32 if a["componentType"] == 5126 else np.uint32
    return np.frombuffer(b, dtype, a["count"] * width, v["byteOffset"]).reshape(a["count"], width)
attr = g["meshes"][0]["primitives"][0]["attributes"]
pos, uv, idx = accessor(attr["POSITION"], 3), accessor(attr["TEXCOORD_0"], 2), accessor(g["meshes"][0]["primitives"][0]["indices"], 1)
root, maps = read_spax(sys.argv[2]); mesh = root.find("material").find("mesh")
n, f = int(mesh.get("vertices")), int(mesh.get("faces"))
p = maps["mesh_positions"].reshape(-1, 3)[:n].astype(float); t = maps["mesh_uvs"].reshape(-1, 2)[:n].astype(float)
h, w = maps["kd"].shape[:2]
assert len(pos) == n and len(idx) == 3 * f, (len(pos), n)
assert np.abs(pos - np.stack([p[:, 0], p[:, 2], -p[:, 1]], 1) / 1000).max() < 1e-7
assert np.abs(uv[:, 0] - (t[:, 0] * (w - 1) + 0.5) / w).max() < 1e-6 and np.abs(uv[:, 1] - (1 - (t[:, 1] * (h - 1) + 0.5) / h)).max() < 1e-6
assert (idx.reshape(-1, 3) == maps["mesh_faces"].reshape(-1, 3)[:f]).all()
PY
expect_error 2 "vase.spax: a scanned object .its texels lie on a mesh.: spax export --to mtlx" -- "$SPAX" export "$T/vase.spax" --to mtlx -o "$T/x.mtlx"
expect_error 2 "spax export --to pbrt .its normal maps and lobe axes would follow the atlas's u" -- "$SPAX" export "$T/vase.spax" --to pbrt -o "$T/x.pbrt"
expect_error 2 "a scanned object .its texels lie on a mesh.: spax view takes flat materials" -- "$SPAX" view "$T/vase.spax" -o "$T/x"
# The other two backends on the same atlas: the dichromatic model and a small BTF (their unseen
# texels, the gutters among them, take the nearest seen texel's values: no dark seams).
"$SPAX" scan "$T/dscan" --model blinn-phong -o "$T/vbp.spax" --quiet || fail "dichromatic scan of an object"
"$SPAX" scan "$T/dscan" --model btf --btf-sampling "0:1,30:6,60:8" --btf-components 5 -o "$T/vbtf.spax" --quiet || fail "BTF scan of an object"
for m in vbp vbtf; do
  "$SPAX" render "$T/$m.spax" --illuminant D65 --size 128x128 --spp 1 -o "$T/$m.exr" --quiet || fail "render the $m object"
done
"$PY" - "$T/vscan.exr" "$T/vbp.exr" "$T/vbtf.exr" <<'PY' || fail "the backends' objects render differently"
import sys, numpy as np, OpenImageIO as oiio
ward, bp, btf = (oiio.ImageBuf(p).get_pixels(oiio.FLOAT)[..., 1] for p in sys.argv[1:])
on = ward > 0
for name, y in (("dichromatic", bp), ("btf", btf)):
    assert ((y > 0) == on).mean() > 0.95, name  # the same mesh, the same framing (0.987 and 0.970 when written)
    dark = (y[on] < 0.02 * np.median(ward[on])).mean(); assert dark < 0.05, (name, dark)  # no black seams (0.024 and 0.025)
    assert abs(np.median(y[on] / np.maximum(ward[on], 1e-6)) - 1) < 0.2, name
PY
[ -e "$T/x.mtlx" ] || [ -e "$T/x.pbrt" ] || [ -e "$T/x.spax" ] || [ -e "$T/x" ] && fail "a refused command left an output"
finish
