#!/usr/bin/env bash
# Every command's outputs: written under folders that do not exist yet (made as `mkdir -p`
# would), and refused before any work when they cannot be written (a parent that is a file, a
# folder where no file can be created, an existing folder that must be new, one path given for
# two outputs), with exit 2, the path and the reason, and nothing written. The refusals are run
# with work that would take minutes (a 4096² capture, …) under a 60 s guard: a command that
# looked at its output only after the work would be stopped and fail here.
. "$(dirname "$0")/lib.bash"

N="$T/new/a/b"  # no part of it exists yet
"$PY" - "$T" <<'PY' || fail "making the inputs"
import sys, numpy as np, OpenImageIO as oiio
d = sys.argv[1]; rng = np.random.default_rng(5)
def save(name, a, fmt):
    b = oiio.ImageBuf(oiio.ImageSpec(a.shape[1], a.shape[0], a.shape[2], fmt)); b.set_pixels(oiio.ROI(), a); assert b.write(f"{d}/{name}")
E = np.exp(rng.uniform(-3, 1, (16, 16, 1)))  # brackets of a gamma camera
for k, t in enumerate([1/16, 1/4, 1, 4]):
    save(f"e{k}.png", np.clip(255 * np.clip(E * t, 0, 1) ** (1 / 2.2), 0, 255).astype(np.uint8), oiio.UINT8)
n = 16; yy, xx = np.mgrid[0:n, 0:n]; x = (xx - 7.5) / 7; y = (7.5 - yy) / 7  # a Lambert hemisphere under 8 lights
z = np.sqrt(np.clip(1 - x * x - y * y, 0.05, 1)); N = np.stack([x, y, z], -1) / np.sqrt(x * x + y * y + z * z)[..., None]
th = np.radians(30); L = [(np.sin(th) * np.cos(p), np.sin(th) * np.sin(p), np.cos(th)) for p in np.linspace(0, 2 * np.pi, 8, endpoint=False)]
for i, l in enumerate(L):
    save(f"im{i}.png", np.round(0.5 * np.clip(N @ np.array(l), 0, 1)[..., None] * 65535).astype(np.uint16), oiio.UINT16)
open(f"{d}/list.txt", "w").write("".join(f"im{i}.png\n" for i in range(8)))
open(f"{d}/dirs.txt", "w").write("".join(" ".join(f"{v:.9f}" for v in l) + "\n" for l in L))
names = [l.split()[0] for l in open("/usr/share/color/argyll/ref/ColorChecker.cie") if l[:1] in "ABCD" and l.split()[0][1:].isdigit()]
with open(f"{d}/bands.csv", "w") as o:
    o.write("band," + ",".join(names) + "\n")
    for k in range(3): o.write(f"{k + 1}," + ",".join(f"{v:.6f}" for v in rng.uniform(0.05, 0.9, len(names))) + "\n")
PY
"$SPAX" simulate --material builtin:tile --material-resolution 32 --resolution 32 --turntable-steps 1 --white-leds 8 --filtered-leds 1 \
  --filters 3 --exposures 2 --shortest-exposure 0.001 -o "$N/cap" --quiet || fail "simulate into a new folder"
"$SPAX" material builtin:tile --resolution 16 -o "$N/m/tile.spax" || fail "material into a new folder"
"$PY" "$(dirname "$0")/dome_sphere.py" mirror "$T/mirror" || fail "rendering a mirror sphere"
M="$N/m/tile.spax"

# 1. Outputs under folders that do not exist yet.
ok() { "$@" >"$T/log" 2>&1 || fail "$*: $(head -c 400 "$T/log")"; }
ok "$SPAX" color illuminant D65 -o "$N/c/d65.csv"
ok "$SPAX" color calibrate --measured "$T/bands.csv" --reference /usr/share/color/argyll/ref/ColorChecker.cie -o "$N/cal/m.csv" --report "$N/cal2/r.json"
ok "$SPAX" render "$M" --illuminant D65 --size 16x16 -o "$N/r/r.png" --quiet
ok "$SPAX" audit "$M" --illuminants D65 --size 16x16 -o "$N/audit" --quiet
ok "$SPAX" convert "$M" "$N/cv/tile.spax"
ok "$SPAX" convert "$M" "$N/cv2/maps"
ok "$SPAX" patterns --projector 8x4 -o "$N/pat"
ok "$SPAX" hdr "$N/cap" -o "$N/h/calibrated" --quiet
ok "$SPAX" hdr merge "$T"/e{0,1,2,3}.png --exposure-times 0.0625 0.25 1 4 --response debevec --response-out "$N/hm/c.csv" -o "$N/hm2/m.exr"
ok "$SPAX" geometry "$N/cap" -o "$N/g/h.exr" --points "$N/g2/p.ply" --quiet
ok "$SPAX" scan "$N/cap" -o "$N/s/m.spax" --report "$N/s2/r.json" --clusters 2 --quiet
ok "$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" --model lambert -o "$N/f/m.spax" --normals-out "$N/f2/n.exr" --quiet
ok "$SPAX" lights --sphere "$T/mirror/list.txt" --mask "$T/mirror/mask.png" --white "$T/mirror/white_mask.png" --intensities-out "$N/l2/i.txt" -o "$N/l/d.txt" --quiet
ok "$SPAX" export "$M" --to gltf -o "$N/e/gltf" --quiet
ok "$SPAX" view "$M" -o "$N/v/page" --quiet
for f in c/d65.csv cal/m.csv cal2/r.json r/r.png audit/index.html cv/tile.spax cv2/maps/material.xml pat/00_white.png h/calibrated/frames.csv \
         hm/c.csv hm2/m.exr g/h.exr g2/p.ply s/m.spax s2/r.json f/m.spax f2/n.exr l/d.txt l2/i.txt e/gltf/material.gltf v/page/index.html; do
  [ -s "$N/$f" ] || fail "$N/$f was not written"
done
[ -z "$(find "$T" -name '*.tmp-*' -o -name '.spax-probe-*')" ] || fail "temporary files left: $(find "$T" -name '*.tmp-*' -o -name '.spax-probe-*')"

# 2. Refused at once. A parent that is a file, for every command and every output option.
touch "$T/file"
B="$T/file/sub"
refused() {  # refused PATTERN -- command...: exit 2 within the guard, the pattern in the message
  local pattern=$1; shift 2
  local start=$(date +%s%N)
  expect_error 2 "$pattern" -- timeout 60 "$@"
  echo "$(( ($(date +%s%N) - start) / 1000000 )) ms: ${*:2:2}" >>"$T/times"
}
F="$T/file is a file, not a folder"
refused "$B/d65.csv: cannot be written: $F" -- "$SPAX" color illuminant D65 -o "$B/d65.csv"
refused "$B/m.csv: cannot be written" -- "$SPAX" color calibrate --measured "$T/bands.csv" --reference /usr/share/color/argyll/ref/ColorChecker.cie -o "$B/m.csv"
refused "$B/r.json: cannot be written" -- "$SPAX" color calibrate --measured "$T/bands.csv" --reference /usr/share/color/argyll/ref/ColorChecker.cie --report "$B/r.json"
refused "$B/r.png: cannot be written: $F" -- "$SPAX" render builtin:tile --resolution 2048 --illuminant D65 --size 4096x4096 -o "$B/r.png"
refused "$B/audit: cannot be written: $F" -- "$SPAX" audit builtin:tile --resolution 2048 --size 4096x4096 -o "$B/audit"
refused "$B/x.spax: cannot be written: $F" -- "$SPAX" material builtin:tile --resolution 4096 -o "$B/x.spax"
refused "$B/x.spax: cannot be written: $F" -- "$SPAX" convert builtin:tile --resolution 4096 "$B/x.spax"
refused "$B/maps: cannot be written: $F" -- "$SPAX" convert builtin:tile --resolution 4096 "$B/maps"
refused "$B/pat: cannot be written: $F" -- "$SPAX" patterns --projector 8192x8192 -o "$B/pat"
refused "$B/cap: cannot be written: $F" -- "$SPAX" simulate --material builtin:tile --resolution 4096 --turntable-steps 8 -o "$B/cap"
refused "$B/h: cannot be written: $F" -- "$SPAX" hdr "$N/cap" -o "$B/h"
refused "$B/m.exr: cannot be written: $F" -- "$SPAX" hdr merge "$T"/e{0,1,2,3}.png --exposure-times 0.0625 0.25 1 4 -o "$B/m.exr"
refused "$B/c.csv: cannot be written: $F" -- "$SPAX" hdr merge "$T"/e{0,1,2,3}.png --exposure-times 0.0625 0.25 1 4 --response-out "$B/c.csv" -o "$T/m.exr"
refused "$B/h.exr: cannot be written: $F" -- "$SPAX" geometry "$N/cap" -o "$B/h.exr"
refused "$B/p.ply: cannot be written: $F" -- "$SPAX" geometry "$N/cap" -o "$T/h.exr" --points "$B/p.ply"
refused "$B/m.spax: cannot be written: $F" -- "$SPAX" scan "$N/cap" -o "$B/m.spax"
refused "$B/r.json: cannot be written: $F" -- "$SPAX" scan "$N/cap" -o "$T/m.spax" --report "$B/r.json"
refused "$B/m.spax: cannot be written: $F" -- "$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" -o "$B/m.spax"
refused "$B/n.exr: cannot be written: $F" -- "$SPAX" fit-images --images "$T/list.txt" --lights "$T/dirs.txt" -o "$T/f.spax" --normals-out "$B/n.exr"
refused "$B/d.txt: cannot be written: $F" -- "$SPAX" lights --sphere "$T/mirror/list.txt" --mask "$T/mirror/mask.png" -o "$B/d.txt"
refused "$B/i.txt: cannot be written: $F" -- "$SPAX" lights --sphere "$T/mirror/list.txt" --mask "$T/mirror/mask.png" --white "$T/mirror/white_mask.png" --intensities-out "$B/i.txt" -o "$T/d.txt"
refused "$B/gltf: cannot be written: $F" -- "$SPAX" export builtin:tile --resolution 4096 --to gltf -o "$B/gltf"
refused "$B/page: cannot be written: $F" -- "$SPAX" view builtin:tile --resolution 4096 -o "$B/page"
refused "$B/demo: cannot be written: $F" -- "$SPAX" demo -o "$B/demo"
refused "$B/demo: cannot be written: $F" -- "$SPAX" demo --model btf -o "$B/demo"

# A folder where no file can be created (sysfs refuses new files to root as well), an output
# that is a folder, a folder that must be new, one path for two outputs.
refused "/sys/spax-test/cap: cannot be written: cannot create files in /sys: Permission denied" -- \
  "$SPAX" simulate --material builtin:tile --resolution 4096 --turntable-steps 8 -o /sys/spax-test/cap
refused "/sys/m.spax: cannot be written: cannot create files in /sys" -- "$SPAX" scan "$N/cap" -o /sys/m.spax
if [ "$(id -u)" != 0 ]; then  # permissions bind everyone but root
  mkdir "$T/ro" && chmod 555 "$T/ro"
  refused "$T/ro/x/m.spax: cannot be written: cannot create files in $T/ro: Permission denied" -- "$SPAX" scan "$N/cap" -o "$T/ro/x/m.spax"
fi
refused "$N: is a folder; give a file name" -- "$SPAX" scan "$N/cap" -o "$N"
refused "$T/new/: names a folder; give a file name" -- "$SPAX" render builtin:tile --illuminant D65 -o "$T/new/"
refused "$N/cap: already exists; choose a new folder" -- "$SPAX" simulate --material builtin:tile --resolution 4096 -o "$N/cap"
refused "$N/cap: already exists; choose a new folder" -- "$SPAX" demo -o "$N/cap"
refused "$N/cap: already exists; choose a new folder" -- "$SPAX" convert "$M" "$N/cap"
refused "$T/file: exists and is not a folder" -- "$SPAX" audit builtin:tile --resolution 2048 -o "$T/file"
refused "-o $T/r.json and --report $T/./r.json name the same file" -- "$SPAX" scan "$N/cap" -o "$T/r.json" --report "$T/./r.json"
[ -f "$T/file" ] && [ ! -e "$T/m.spax" ] && [ ! -e "$T/h.exr" ] && [ ! -e "$T/m.exr" ] && [ ! -e "$T/f.spax" ] && [ ! -e "$T/r.json" ] && [ ! -e "$T/d.txt" ] || fail "an output was written despite a refusal"
[ -z "$(find "$T" -name '*.tmp-*' -o -name '.spax-probe-*')" ] || fail "temporary files left after refusals"
[ ! -e /sys/spax-test ] || fail "/sys/spax-test was created"
cat "$T/times"
finish
