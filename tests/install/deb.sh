#!/usr/bin/env bash
# The Debian package: cpack -G DEB of the build tree declares its Debian dependencies (from the
# shared libraries it links, never spax's own), holds the Python module where Debian's python3
# looks, and, unpacked into a scratch root (dpkg -x), runs spax --version, spax demo, spax view
# and `import spax` from there; `man spax-scan` reads its man page.
# usage: deb.sh BUILD_DIR SOURCE_DIR
set -u
BUILD=$1 SRC=$2
. "$SRC/tests/cli/lib.bash" ""
(cd "$T" && cpack -G DEB --config "$BUILD/CPackConfig.cmake" -B "$T/pkg") >"$T/cpack.log" 2>&1 || fail "cpack: $(tail -5 "$T/cpack.log")"
version=$(sed -nE 's/^project\(spax VERSION ([0-9.]+).*/\1/p' "$SRC/CMakeLists.txt")
DEB=$T/pkg/spax_${version}_amd64.deb
[ -s "$DEB" ] || { fail "no $DEB ($(ls "$T/pkg"))"; finish; }
depends=$(dpkg-deb -f "$DEB" Depends)
for lib in libc6 libstdc++6 libopenexr libpng16-16 libopencolorio libxml2 libzstd1 libopenblas libopencv-imgproc; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib: $depends"
done
grep -q "libspax" <<<"$depends" && fail "Depends names spax's own libraries: $depends"
dpkg-deb -c "$DEB" | grep -q "./usr/lib/python3/dist-packages/spax/_spax.cpython" || fail "the package has no Python module in /usr/lib/python3/dist-packages"

R=$T/root
dpkg -x "$DEB" "$R" || fail "dpkg -x"
# The man pages, as man finds them under the package's /usr/share/man.
for page in spax spax-scan spax-color spax-demo spax-info; do
  [ -s "$R/usr/share/man/man1/$page.1" ] || fail "the package has no man page $page.1"
done
MANPATH="$R/usr/share/man" MANPAGER=cat COLUMNS=100 man spax-scan 2>"$T/man.err" | grep -q -- "--fill-outliers" || fail "man spax-scan from the package: $(head -c 200 "$T/man.err")"
"$R/usr/bin/spax" --version | grep -qx "spax $version" || fail "spax --version from the package"
"$R/usr/bin/spax" demo --size small -o "$T/demo" --quiet >"$T/demo.log" 2>&1 || fail "spax demo from the package: $(tail -5 "$T/demo.log")"
json_check "$T/demo/report.json" 'j["recovery"]["texels"] > 0 and j["appearance"]["D65"]["pixels"] > 10000'
"$R/usr/bin/spax" view "$T/demo/material.spax" -o "$T/view" --quiet || fail "spax view from the package"
cmp -s "$T/view/three.min.js" "$R/usr/share/spax/three.min.js" || fail "the page's three.js is not the package's"
PYTHONPATH="$R/usr/lib/python3/dist-packages" PYTHONDONTWRITEBYTECODE=1 "$PY" -c "
import sys, spax
assert spax.__file__.startswith('$R'), spax.__file__
m = spax.read('$T/demo/material.spax')
assert m.representation == 'svbrdf-ward' and m.maps['kd'].shape[:2] == (m.height, m.width)
" || fail "import spax from the package"
finish
