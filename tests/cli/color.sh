#!/usr/bin/env bash
# spax color: outputs, and every bad input gives exit 2, a message naming file and line, no output file.
. "$(dirname "$0")/lib.bash"

printf 'wavelength_nm,white,grey\n380,1,0.5\n500,1,0.5\n780,1,0.5\n' >"$T/s.csv"
"$SPAX" color lab --illuminant D65 --observer 1931 --in "$T/s.csv" --json >"$T/lab.json" || fail "color lab"
json_check "$T/lab.json" 'j["illuminant"]=="D65" and j["observer"]=="1931"'
json_check "$T/lab.json" '[s["name"] for s in j["samples"]]==["white","grey"]'
json_check "$T/lab.json" 'abs(j["samples"][0]["XYZ"][1]-100)<1e-9 and abs(j["samples"][0]["Lab"][0]-100)<1e-9'
json_check "$T/lab.json" 'abs(j["samples"][0]["Lab"][1])<1e-9 and abs(j["samples"][1]["Lab"][0]-76.0693)<1e-4'
"$SPAX" color lab --illuminant A --observer 1964 --in "$T/s.csv" | grep -q '^white,' || fail "color lab text output"

printf 'L1,a1,b1,L2,a2,b2\n50,0,0,50,0,0\n50,2.6772,-79.7751,50,0,-82.7485\n' >"$T/p.csv"
"$SPAX" color delta-e --formula 2000 --in "$T/p.csv" --json >"$T/de.json" || fail "color delta-e"
json_check "$T/de.json" 'j["formula"]=="2000" and j["deltaE"][0]==0 and abs(j["deltaE"][1]-2.0425)<1e-4'
for f in 76 94 94t cmc cmc11; do "$SPAX" color delta-e --formula $f --in "$T/p.csv" >/dev/null || fail "delta-e $f"; done

"$SPAX" color illuminant HP1 >"$T/hp1.txt" || fail "color illuminant"
grep -q 'x 0.53300, y 0.4149' "$T/hp1.txt" || fail "HP1 chromaticity line: $(head -1 "$T/hp1.txt")"
[ "$(grep -c '^[0-9]' "$T/hp1.txt")" = 81 ] || fail "HP1 SPD rows on 380:780:5"
"$SPAX" color illuminant D6500K --grid 400:700:10 --json >"$T/d.json" || fail "illuminant --json"
json_check "$T/d.json" 'len(j["values"])==31 and abs(j["CCT"]-6500)<5'
"$SPAX" color illuminant A -o "$T/a.sp" >/dev/null && [ -s "$T/a.sp" ] || fail "illuminant -o"
"$SPAX" color lab --illuminant "$T/a.sp" --in "$T/s.csv" --json >"$T/fromfile.json" || fail "illuminant from a file"
"$SPAX" color lab --illuminant A --in "$T/s.csv" --json >"$T/byname.json"
"$PY" -c "
import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2]))
assert all(abs(x-y)<1e-6 for x,y in zip(a['samples'][1]['Lab'],b['samples'][1]['Lab']))" "$T/fromfile.json" "$T/byname.json" || fail "an SPD file gives what its name gives"

# --help, --version, help
for c in "color lab" "color delta-e" "color illuminant"; do "$SPAX" $c --help | grep -q usage || fail "$c --help"; done
"$SPAX" --version | grep -Eq '^spax [0-9]' || fail "--version"
"$SPAX" help | grep -q "color lab" || fail "help"

# Bad input.
expect_error 2 "unknown illuminant 'NOPE'.*nearest names" -- "$SPAX" color lab --illuminant NOPE --in "$T/s.csv"
expect_error 2 "nearest names: D65" -- "$SPAX" color illuminant D66
expect_error 2 "out of the CIE D-series range" -- "$SPAX" color illuminant D3000K
expect_error 2 "unknown observer" -- "$SPAX" color lab --observer 1976 --in "$T/s.csv"
expect_error 2 "missing required option --in" -- "$SPAX" color lab
expect_error 2 "unknown option '--bogus'" -- "$SPAX" color lab --bogus --in "$T/s.csv"
expect_error 2 "cannot open" -- "$SPAX" color lab --in "$T/none.csv"
: >"$T/empty.csv"
expect_error 2 "empty.csv: empty file" -- "$SPAX" color lab --in "$T/empty.csv"
printf 'nm,a,a\n400,1,1\n' >"$T/dup.csv"
expect_error 2 "dup.csv:1: column name 'a' appears twice" -- "$SPAX" color lab --in "$T/dup.csv"
printf 'nm,a,b\n400,1,1\n500,1\n' >"$T/short.csv"
expect_error 2 "short.csv:3: expected 3 fields" -- "$SPAX" color lab --in "$T/short.csv"
printf 'nm,a\n500,1\n400,1\n' >"$T/order.csv"
expect_error 2 "order.csv:3: wavelength 400 nm does not increase" -- "$SPAX" color lab --in "$T/order.csv"
printf 'nm,a\n400,NaN\n' >"$T/nan.csv"
expect_error 2 "nan.csv:2: column 'a': 'NaN' is not a finite number" -- "$SPAX" color lab --in "$T/nan.csv"
printf 'nm,a\n400,inf\n' >"$T/inf.csv"
expect_error 2 "inf.csv:2" -- "$SPAX" color lab --in "$T/inf.csv"
printf 'nm,lamp\n400,1\n500,-2\n' >"$T/neg.csv"
expect_error 2 "neg.csv: spectrum 'lamp' is negative" -- "$SPAX" color lab --illuminant "$T/neg.csv" --in "$T/s.csv"
expect_error 2 "neg.csv: spectrum 'lamp' is negative" -- "$SPAX" color illuminant "$T/neg.csv" -o "$T/never.csv"
[ ! -e "$T/never.csv" ] || fail "an output file was written despite the error"
printf 'L1,a1,b1,L2,a2\n1,2,3,4,5\n' >"$T/pairs5.csv"
expect_error 2 "at least 6 are needed" -- "$SPAX" color delta-e --in "$T/pairs5.csv"
printf 'L1,a1,b1,L2,a2,x\n1,2,3,4,5,6\n' >"$T/pairsx.csv"
expect_error 2 "pairsx.csv:1: missing column 'b2'" -- "$SPAX" color delta-e --in "$T/pairsx.csv"
expect_error 2 "unknown delta-E formula" -- "$SPAX" color delta-e --formula 99 --in "$T/p.csv"
expect_error 2 "expected START:END:STEP" -- "$SPAX" color illuminant A --grid 380-780
"$SPAX" color illuminant A -o "$T/no/such/dir/x.csv" && [ -s "$T/no/such/dir/x.csv" ] || fail "an output under missing folders (made as mkdir -p would)"
expect_error 2 "y.csv: cannot be written: .*/x.csv is a file, not a folder" -- "$SPAX" color illuminant A -o "$T/no/such/dir/x.csv/y.csv"
expect_error 2 "unknown command" -- "$SPAX" colour
# Spectra measured at 10 nm: ASTM E308's weights at their own wavelengths by default (the method
# named in the JSON), closer to the 5 nm data's own integral than interpolating to 5 nm first.
TCS=$(dirname "$0")/../../data/cie_tcs_5nm.csv
"$PY" - "$TCS" "$T/tcs10.csv" <<'PY' || fail "subsampling the CIE test colour samples"
import sys
rows = [l for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
open(sys.argv[2], "w").write(rows[0] + "".join(r for r in rows[1:] if float(r.split(",")[0]) % 10 == 0))
PY
"$SPAX" color lab --in "$TCS" --illuminant D50 --method astm-e308 --json >"$T/tcs5.json" || fail "color lab --method astm-e308 of 5 nm data"
"$SPAX" color lab --in "$T/tcs10.csv" --illuminant D50 --json >"$T/tcs10.json" || fail "color lab of 10 nm data"
"$SPAX" color lab --in "$T/tcs10.csv" --illuminant D50 --method cie015 --json >"$T/tcs10c.json" || fail "color lab --method cie015"
json_check "$T/tcs10.json" 'j["method"].startswith("astm-e308 (ASTM E2022 weights at 10 nm, 380-780 nm") and "grid" not in j'
json_check "$T/tcs10c.json" 'j["method"].startswith("cie015") and j["grid"] == "380:780:5"'
"$PY" - "$T/tcs5.json" "$T/tcs10.json" "$T/tcs10c.json" <<'PY' || fail "ASTM E308 weights are not closer than interpolating to 5 nm"
import json, sys, numpy as np
ref, e308, cie = ([s["Lab"] for s in json.load(open(p))["samples"]] for p in sys.argv[1:4])
d = lambda x: np.linalg.norm(np.array(x) - np.array(ref), axis=1).mean()
print(f"CIE TCS at 10 nm under D50, mean ΔE76 to the 5 nm data's integral: ASTM E308 {d(e308):.3f}, interpolated to 5 nm {d(cie):.3f}")
assert d(e308) < 0.9 * d(cie), (d(e308), d(cie))
PY
expect_error 2 "--grid applies to the cie015 method" -- "$SPAX" color lab --in "$T/tcs10.csv" --method astm-e308 --grid 380:780:5
expect_error 2 "--method 'astm': use auto, cie015, astm-e308 or astm-e308-bandpass" -- "$SPAX" color lab --in "$T/tcs10.csv" --method astm
printf 'wavelength_nm,a\n385,0.5\n395,0.5\n405,0.5\n415,0.6\n' >"$T/off.csv"
expect_error 2 "off.csv: ASTM E308 weights need data at a regular whole-nm interval on the grid through 360 nm" -- "$SPAX" color lab --in "$T/off.csv" --method astm-e308
"$SPAX" color lab --in "$T/off.csv" --json >"$T/off.json" || fail "color lab of 385-415 nm data"
json_check "$T/off.json" 'j["method"].startswith("cie015")'
finish
