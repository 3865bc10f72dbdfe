#!/usr/bin/env bash
# Install, move the prefix, and use it as a user would: nothing in it names the source or build
# tree; spax runs from the moved prefix (three.js from share/spax); examples/relight and
# examples/lab build against it with find_package(spax) and agree with spax render and spax
# color lab; `import spax` loads from it.
# usage: find_package.sh BUILD_DIR SOURCE_DIR
set -u
BUILD=$1 SRC=$2
. "$SRC/tests/cli/lib.bash" ""
cmake --install "$BUILD" --prefix "$T/prefix" >"$T/install.log" 2>&1 || fail "cmake --install: $(tail -5 "$T/install.log")"
mv "$T/prefix" "$T/moved"
P=$T/moved
# Nothing may point back into the trees it was built from (strings of every file, binaries too).
for f in $(find "$P" -type f); do
  if strings "$f" | grep -Fq -e "$(realpath "$SRC")" -e "$(realpath "$BUILD")"; then fail "$f names the source or build tree"; fi
done
for f in bin/spax bin/spax-bench lib/libspax_spectral.so lib/libspax_formats.so lib/spax/libspax_photo.so share/spax/three.min.js share/spax/three.LICENSE \
         include/spax/spax.hpp include/spax/version.hpp include/spax/render/scene/renderer.hpp lib/cmake/spax/spaxConfig.cmake; do
  [ -e "$P/$f" ] || fail "the install has no $f"
done
[ -e "$P/include/spax/formats/images/photo_plugin.h" ] && fail "the plugin's internal header is installed"
# man spax and man spax-COMMAND from the moved prefix (pandoc made them from docs/cli/ at build time).
for c in $("$P/bin/spax" help | sed -nE 's/^  ([a-z][a-z-]*) .*/\1/p' | grep -v '^help$' | sort -u); do
  [ -s "$P/share/man/man1/spax-$c.1" ] || fail "the install has no man page spax-$c.1"
done
man_text=$(MANPATH="$P/share/man" MANPAGER=cat COLUMNS=100 man spax-scan 2>&1) || fail "man spax-scan: $man_text"
grep -q -- "--tile-texels" <<<"$man_text" || fail "man spax-scan does not document --tile-texels"
MANPATH="$P/share/man" MANPAGER=cat man spax 2>&1 | grep -q "The spax manual" || fail "man spax is not the manual's index"

V=$("$P/bin/spax" --version) || fail "installed spax --version"
[ "$V" = "spax $(sed -nE 's/^project\(spax VERSION ([0-9.]+).*/\1/p' "$SRC/CMakeLists.txt")" ] || fail "version '$V'"
"$P/bin/spax" material builtin:tile --resolution 32 -o "$T/tile.spax" >/dev/null || fail "installed spax material"
"$P/bin/spax" view "$T/tile.spax" -o "$T/page" --quiet || fail "installed spax view"
cmp -s "$T/page/three.min.js" "$SRC/node_modules/three/build/three.min.js" || fail "the page's three.js is not share/spax's"

# The two examples, configured with only the moved prefix to find spax by.
for ex in relight lab; do
  cmake -S "$SRC/examples/$ex" -B "$T/build-$ex" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_BUILD_TYPE=Release >"$T/$ex.log" 2>&1 &&
    cmake --build "$T/build-$ex" -j2 >>"$T/$ex.log" 2>&1 || fail "building examples/$ex against the install: $(grep -m3 -iE 'error|not found' "$T/$ex.log")"
  grep -q "spax_DIR:PATH=$P/lib/cmake/spax" "$T/build-$ex/CMakeCache.txt" || fail "examples/$ex found spax elsewhere: $(grep spax_DIR "$T/build-$ex/CMakeCache.txt")"
done
"$T/build-relight/relight" "$T/tile.spax" A "$T/relit.exr" >"$T/relight.out" || fail "relight: $(cat "$T/relight.out")"
"$P/bin/spax" render "$T/tile.spax" --illuminant A --light dir:45,0 --size 256x256 --spp 1 -o "$T/render.exr" --quiet || fail "spax render"
"$PY" - "$T/relit.exr" "$T/render.exr" <<'PY' || fail "relight's image differs from spax render's"
import sys, numpy as np, OpenImageIO as oiio
a, b = (oiio.ImageBuf(p).get_pixels(oiio.FLOAT) for p in sys.argv[1:3])
assert a.shape == b.shape == (256, 256, 3) and np.array_equal(a, b) and a[..., 1].mean() > 0.05, (a.shape, b.shape)
PY
printf 'wavelength,grey,ramp\n380,0.5,0.1\n580,0.5,0.5\n780,0.5,0.9\n' >"$T/s.csv"
"$T/build-lab/lab" "$T/s.csv" D50 >"$T/lab.out" || fail "lab: $(cat "$T/lab.out")"
"$P/bin/spax" color lab --in "$T/s.csv" --illuminant D50 --json >"$T/lab.json" || fail "spax color lab"
"$PY" - "$T/lab.out" "$T/lab.json" <<'PY' || fail "lab's L*a*b* differs from spax color lab's"
import sys, json, numpy as np
rows = [l.split() for l in open(sys.argv[1])]
ref = json.load(open(sys.argv[2]))["samples"]
assert [r[0] for r in rows] == [s["name"] for s in ref]
np.testing.assert_allclose([[float(v) for v in r[1:]] for r in rows], [s["XYZ"] + s["Lab"] for s in ref], atol=6e-5)
PY
"$T/build-lab/lab" "$T/missing.csv" 2>"$T/err" && fail "lab accepted a missing file"
grep -q "missing.csv" "$T/err" || fail "lab's error does not name the file: $(cat "$T/err")"

# Python from the moved prefix.
PYTHONPATH="$P/lib/python3/dist-packages" PYTHONDONTWRITEBYTECODE=1 "$PY" - "$P" "$T/tile.spax" "$T/render.exr" <<'PY' || fail "import spax from the install"
import sys, numpy as np, OpenImageIO as oiio
import spax
assert spax.__file__.startswith(sys.argv[1]), spax.__file__
image = spax.render(sys.argv[2], illuminant="A", light=(45, 0), size=(256, 256))
assert np.array_equal(image, oiio.ImageBuf(sys.argv[3]).get_pixels(oiio.FLOAT))
PY
finish
