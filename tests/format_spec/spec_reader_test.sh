#!/usr/bin/env bash
# docs/format.md kept honest: a reader written from the spec alone (spec_reader.py) reads
# multi-tile f32 and f16 maps (edge tiles narrower and shorter) and a BTF's DFMF factors, and
# agrees byte for byte with spax's own reading of every map (spax_map_dump).
. "$(dirname "$0")/../cli/lib.bash"
DUMP=$2
HERE=$(dirname "$0")

"$SPAX" material builtin:tile --resolution 300 -o "$T/f32.spax" || fail "material f32"
"$SPAX" material builtin:tile --resolution 300 --half --tile 64 -o "$T/f16.spax" || fail "material f16"
"$SPAX" simulate --material builtin:tile --material-resolution 48 --resolution 40 --turntable-steps 1 --white-leds 8 --filtered-leds 1 \
  --filters 2 --exposures 2 --shortest-exposure 0.001 -o "$T/cap" --quiet || fail "simulate"
"$SPAX" scan "$T/cap" -o "$T/btf.spax" --model btf --btf-sampling "0:1,40:6" --btf-components 5 --quiet >"$T/log" 2>&1 || fail "scan --model btf: $(cat "$T/log")"
"$SPAX" convert "$T/btf.spax" "$T/btf16.spax" --half --tile 16 || fail "convert the BTF to f16, 16-texel tiles"

for f in f32 f16 btf btf16; do
  mkdir "$T/$f" && "$DUMP" "$T/$f.spax" "$T/$f" >"$T/$f/maps.txt" || fail "spax_map_dump $f.spax"
done
"$PY" - "$T" "$HERE" <<'PY' || fail "the spec's reader disagrees with spax"
import sys, numpy as np
d = sys.argv[1]; sys.path.insert(0, sys.argv[2])
from spec_reader import read_spax, DTYPES
multi = {}
for f in ("f32", "f16", "btf", "btf16"):
    root, maps = read_spax(f"{d}/{f}.spax")
    listed = [l.split() for l in open(f"{d}/{f}/maps.txt")]
    assert sorted(maps) == sorted(l[0] for l in listed), (f, sorted(maps))
    for name, dtype, w, h, c, tiles in listed:
        a = maps[name]
        assert a.shape == (int(h), int(w), int(c)) and a.dtype == np.dtype(DTYPES[dtype]), (f, name, a.shape, a.dtype)
        ref = np.fromfile(f"{d}/{f}/{name}.raw", a.dtype).reshape(a.shape)
        assert a.tobytes() == ref.tobytes(), (f, name, "differs from spax's reading")
        if int(tiles) > 1: multi.setdefault(f, []).append((name, dtype, int(tiles)))
    if f.startswith("btf"):
        rep = next(r for r in root.iter("representation"))
        assert rep.get("type") == "btf-dfmf", rep.get("type")
        nv, nl = maps[rep.get("views")].shape[1], maps[rep.get("lights")].shape[1]
        for ch in rep.iter("channel"):
            s, u, sxv = maps[ch.get("s")], maps[ch.get("u")], maps[ch.get("sxv")]
            k = s.shape[1]
            assert u.shape == (nv * nl, k, 1) and sxv.shape[2] == k, (u.shape, sxv.shape)
            # One decorrelated value by the spec's formula, U[v·nL + l] · SxV[texel], is finite.
            assert np.isfinite(u[nv * nl - 1, :, 0].astype(float) @ sxv[3, 5].astype(float))
# The files exercise what the spec had to say: several tiles per map, in f32, f16 and in a BTF.
assert ("kd", "f32", 4) in multi["f32"], multi.get("f32")
assert ("kd", "f16", 25) in multi["f16"] and ("height", "f32", 25) in multi["f16"], multi.get("f16")
assert any(n.startswith("btf_sxv_") and t >= 4 for n, _, t in multi["btf16"]), multi.get("btf16")
assert any(n.startswith("btf_u_") and dt == "f16" and t > 1 for n, dt, t in multi["btf16"]), multi.get("btf16")
print({f: len(v) for f, v in multi.items()}, "multi-tile maps read as spax reads them")
PY
finish
