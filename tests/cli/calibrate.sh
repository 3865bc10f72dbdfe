#!/usr/bin/env bash
# spax color calibrate: band values that are a known linear function of ArgyllCMS's ColorChecker
# reference (plus noise) give back a matrix with ΔE00 near 0; refused inputs.
. "$(dirname "$0")/lib.bash"
REF=/usr/share/color/argyll/ref/ColorChecker.cie

"$PY" - "$T" "$REF" <<'PY' || fail "could not write the band values"
import sys, numpy as np
d, ref = sys.argv[1], sys.argv[2]
rows = [l.split() for l in open(ref)]
start = next(i for i, r in enumerate(rows) if r[:1] == ["BEGIN_DATA"]) + 1
data = [r for r in rows[start:] if r and r[0] != "END_DATA"]
names = [r[0] for r in data]; lab = np.array([[float(v) for v in r[1:4]] for r in data])
w = np.array([96.4212, 100.0, 82.5188])  # D50 (CIE 015, 1931 2°); spax uses its own table's white
f = lambda t: np.where(t > (6/29), t, t / (3 * (6/29)**2) + 4/29)
fy = (lab[:, 0] + 16) / 116; fx = fy + lab[:, 1] / 500; fz = fy - lab[:, 2] / 200
inv = lambda t: np.where(t > 6/29, t**3, 3 * (6/29)**2 * (t - 4/29))
xyz = np.stack([inv(fx), inv(fy), inv(fz)], 1) * w
A = np.random.default_rng(1).uniform(0, 0.01, (6, 3)); bands = xyz @ A.T
with open(f"{d}/bands.csv", "w") as o:
    o.write("band," + ",".join(names) + "\n")
    for k in range(6): o.write(f"{k + 1}," + ",".join(f"{v:.9g}" for v in bands[:, k]) + "\n")
with open(f"{d}/few.csv", "w") as o:
    o.write("band,A01,A02\n")
    for k in range(6): o.write(f"{k + 1},0.1,0.2\n")
with open(f"{d}/stranger.csv", "w") as o:
    o.write("band," + ",".join(names[:23]) + ",Z99\n")
    for k in range(6): o.write(f"{k + 1}," + ",".join("0.1" for _ in range(24)) + "\n")
PY
"$SPAX" color calibrate --measured "$T/bands.csv" --reference "$REF" -o "$T/m.csv" --report "$T/r.json" >"$T/out" || fail "calibrate: $(cat "$T/out")"
grep -q "^A01 " "$T/out" || fail "no per-patch table: $(head -3 "$T/out")"
# Exact linear data: only the white's rounding differs (spax's D50 from the CIE table).
json_check "$T/r.json" "len(j['patches']) == 24 and j['mean_delta_e00'] < 0.05 and j['max_delta_e00'] < 0.2"
[ "$(sed -n 2p "$T/m.csv")" = "band,X,Y,Z" ] && [ "$(grep -c . "$T/m.csv")" = 8 ] || fail "matrix csv: $(cat "$T/m.csv")"
grep -Eq "^# white_xyz 96\.[0-9]+ 100 82\.[0-9]+ \(D50\)$" "$T/m.csv" || fail "the matrix names its white: $(head -n1 "$T/m.csv")"
expect_error 2 "2 patches cannot fix a matrix on 6 bands" -- "$SPAX" color calibrate --measured "$T/few.csv" --reference "$REF"
expect_error 2 "stranger.csv: patch 'Z99' is not in" -- "$SPAX" color calibrate --measured "$T/stranger.csv" --reference "$REF"
expect_error 2 "no XYZ_X/XYZ_Y/XYZ_Z or LAB_L" -- "$SPAX" color calibrate --measured "$T/bands.csv" --reference /usr/share/color/argyll/ref/D50_0.0.sp
expect_error 2 "missing required option --reference" -- "$SPAX" color calibrate --measured "$T/bands.csv"
finish
