#!/usr/bin/env bash
# The BTF backend on the command line: spax scan --model btf to a .spax with a btf-dfmf
# representation, rendered and audited; spax convert to a Bonn .btf and back, exactly; refused
# input (bad sampling and component counts, truncated or corrupt .btf files, a non-BTF to .btf).
. "$(dirname "$0")/lib.bash"

"$SPAX" simulate --material builtin:tile --material-resolution 64 --resolution 64 --turntable-steps 2 --white-leds 12 --filtered-leds 2 \
  --filters 3 --exposures 2 --shortest-exposure 0.001 -o "$T/cap" --quiet || fail "simulate"
"$SPAX" scan "$T/cap" -o "$T/m.spax" --model btf --btf-sampling "0:1,30:6,60:8:22.5" --btf-components 6 --report "$T/r.json" --quiet \
  >"$T/log" 2>&1 || fail "spax scan --model btf: $(cat "$T/log")"
json_check "$T/r.json" '"btf" in j["seconds"] and j["btf"]["components"] == [6, 6, 6, 6] and j["btf"]["directions"] == 15 and 0 < j["btf"]["mean_confidence"] <= 1'
json_check "$T/r.json" 'all(0 <= e < 0.5 for e in j["btf"]["channel_error"]) and j["btf"]["passes"] == 3'
"$SPAX" info "$T/m.spax" >"$T/info" || fail "spax info"
grep -q "representation btf-dfmf" "$T/info" || fail "info: $(cat "$T/info")"
for map in btf_views btf_lights btf_basis btf_s_0 btf_u_3 btf_sxv_3 height; do grep -q "$map" "$T/info" || fail "no $map map: $(cat "$T/info")"; done
"$SPAX" render "$T/m.spax" --illuminant D65 --size 64x64 -o "$T/r.png" --quiet || fail "render of the BTF"
"$SPAX" audit "$T/m.spax" --size 48x48 -o "$T/audit" --quiet || fail "audit of the BTF"
[ -s "$T/audit/audit.json" ] || fail "no audit.json"

# .spax → Bonn .btf (f32 factors) → .spax: the same material, byte for byte.
"$SPAX" convert "$T/m.spax" "$T/m.btf" || fail "convert to .btf"
[ "$(head -c 10 "$T/m.btf")" = '!DFMF08FCR' ] || fail "not a DFMF file"
"$SPAX" convert "$T/m.btf" "$T/back.spax" || fail "convert the .btf back"
"$SPAX" render "$T/back.spax" --illuminant D65 --size 64x64 -o "$T/back.png" --quiet || fail "render of the converted BTF"
"$PY" - "$T/r.png" "$T/back.png" <<'PY' || fail "the .btf round trip renders differently"
import sys, OpenImageIO as oiio
a = oiio.ImageBuf(sys.argv[1]).get_pixels(); b = oiio.ImageBuf(sys.argv[2]).get_pixels()
assert a.shape == b.shape and abs(a - b).max() == 0, abs(a - b).max()
PY
"$SPAX" convert "$T/m.spax" "$T/half.btf" --half || fail "convert to a half .btf"
[ "$(stat -c %s "$T/half.btf")" -lt "$(stat -c %s "$T/m.btf")" ] || fail "half factors are not smaller"

# Refused: a bad sampling or component count, BTF options for a Ward model, an SVBRDF to .btf.
expect_error 2 "inclinations must ascend" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --model btf --btf-sampling "30:6,10:4"
expect_error 2 "not inclination:count" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --model btf --btf-sampling "30"
expect_error 2 "give 1 to 1024" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --model btf --btf-components 0
expect_error 2 "applies to --model btf" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --btf-components 4
"$SPAX" material builtin:tile --resolution 32 -o "$T/tile.spax" || fail "material"
expect_error 2 "holds BTFs; this material's representation is 'svbrdf-ward'" -- "$SPAX" convert "$T/tile.spax" "$T/tile.btf"
[ ! -e "$T/tile.btf" ] || fail "a partial .btf was left"
# Corrupt .btf files: truncated, a wrong signature, a header size that lies, a NaN factor.
size=$(stat -c %s "$T/m.btf")
head -c $((size - 100)) "$T/m.btf" >"$T/short.btf"
expect_error 2 "short.btf: at byte [0-9]+: (the file ends inside|channel 3: .* cannot fit)" -- "$SPAX" convert "$T/short.btf" "$T/y.spax"
printf '!XYZ08FCR!' | cat - <(tail -c +11 "$T/m.btf") >"$T/sig.btf"
expect_error 2 "sig.btf: at byte [0-9]+: signature" -- "$SPAX" convert "$T/sig.btf" "$T/y.spax"
"$PY" - "$T/m.btf" "$T/size.btf" "$T/nan.btf" <<'PY' || fail "corrupting the .btf"
import struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
s = bytearray(b); s[10:14] = struct.pack("<I", struct.unpack("<I", b[10:14])[0] + 4); open(sys.argv[2], "wb").write(s)
n = bytearray(b); n[-4:] = struct.pack("<f", float("nan")); open(sys.argv[3], "wb").write(n)
PY
expect_error 2 "size.btf: at byte [0-9]+: the header says it is" -- "$SPAX" convert "$T/size.btf" "$T/y.spax"
expect_error 2 "nan.btf: channel [0-9]+ has values that are not finite" -- "$SPAX" convert "$T/nan.btf" "$T/y.spax"
[ ! -e "$T/y.spax" ] || fail "a partial .spax was left"
finish
