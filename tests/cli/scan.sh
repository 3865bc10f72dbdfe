#!/usr/bin/env bash
# spax scan: a small virtual capture to a .spax with its fit maps and report; spax demo's
# options; refused input (no standards, no projector, bad options), never a partial output.
. "$(dirname "$0")/lib.bash"

"$SPAX" simulate --material builtin:tile --material-resolution 128 --resolution 96 --turntable-steps 2 --white-leds 12 --filtered-leds 2 \
  --filters 4 --exposures 2 --shortest-exposure 0.001 -o "$T/cap" --quiet || fail "simulate"
"$SPAX" scan "$T/cap" -o "$T/m.spax" --fresnel schlick --threads 2 --report "$T/fit.json" >"$T/log" 2>&1 || fail "spax scan: $(cat "$T/log")"
grep -q "120x120 texels at 1.000 mm, 5 bands" "$T/log" || fail "summary: $(cat "$T/log")"
json_check "$T/fit.json" 'j["texels"] == 14400 and j["bands"] == ["white", "f400", "f500", "f600", "f700"] and j["fit"]["fitted"] > 10000'
json_check "$T/fit.json" 'j["fit"]["fitted"] + j["fit"]["filled"] + j["fit"]["unseen"] == 14400 and 0 < j["fit"]["median_rel_residual"] < 0.2'
json_check "$T/fit.json" 'set(j["seconds"]) == {"calibration", "geometry", "samples", "fit", "material"} and {s["cluster"] for s in j["fit"]["seeds"]} == set(range(8))'
"$SPAX" info "$T/m.spax" >"$T/info" || fail "spax info"
for map in fit_residual fit_iterations fit_flag fit_cluster kd ks alpha phi f0 normal; do grep -q "$map" "$T/info" || fail "no $map map: $(cat "$T/info")"; done
# Through EXR maps and back, the fit maps included, byte for byte.
"$SPAX" convert "$T/m.spax" "$T/maps" && "$SPAX" convert "$T/maps" "$T/back.spax" || fail "convert the scan to EXR maps and back"
cmp -s "$T/m.spax" "$T/back.spax" || fail "the scan's .spax → EXR maps → .spax is not the same file"
# The scanned material renders (and is finite: the reader validates every map).
"$SPAX" render "$T/m.spax" --illuminant D65 --size 64x64 -o "$T/r.png" --quiet || fail "render of the scan"

# The dichromatic backend: its own representation in the file, rendered.
"$SPAX" scan "$T/cap" -o "$T/bp.spax" --model blinn-phong --quiet || fail "spax scan --model blinn-phong"
"$SPAX" info "$T/bp.spax" >"$T/bpinfo" || fail "spax info of the blinn-phong scan"
grep -q "exponent" "$T/bpinfo" || fail "no exponent map: $(cat "$T/bpinfo")"
"$SPAX" render "$T/bp.spax" --illuminant A --size 64x64 -o "$T/bp.png" --quiet || fail "render of the blinn-phong scan"
expect_error 2 "--fresnel schlick applies to the Ward models" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --model blinn-phong --fresnel schlick

# Bad input: no standards, no projector, unknown model, zero threads, missing capture.
cp -r "$T/cap" "$T/nostd"
grep -v '<standard ' "$T/cap/manifest.xml" >"$T/nostd/manifest.xml"
expect_error 2 "standard" -- "$SPAX" scan "$T/nostd" -o "$T/x.spax"
"$SPAX" simulate --material builtin:tile --material-resolution 32 --resolution 16 --turntable-steps 1 --white-leds 1 --filtered-leds 0 \
  --projector off -o "$T/noproj" --quiet
expect_error 2 "has no projector" -- "$SPAX" scan "$T/noproj" -o "$T/x.spax"
expect_error 2 "--model 'phong': use ward-gm, ward-duer, ward, blinn-phong or btf" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --model phong
expect_error 2 "--threads 0: give 1 to 4096" -- "$SPAX" scan "$T/cap" -o "$T/x.spax" --threads 0
expect_error 2 "manifest.xml" -- "$SPAX" scan "$T/none" -o "$T/x.spax"
expect_error 2 "--size 'large': use small or medium" -- "$SPAX" demo --size large -o "$T/d"
[ ! -e "$T/x.spax" ] || fail "a refused scan left x.spax behind"
[ ! -e "$T/d" ] || fail "a refused demo left its folder"
ls "$T" | grep -q tmp- && fail "temporary files left behind"
finish
