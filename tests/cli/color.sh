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
finish
