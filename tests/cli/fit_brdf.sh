#!/usr/bin/env bash
# spax fit-brdf on the real Cornell gonioreflectometer files (tests/data/gonio): the report's
# fields; the fit at least as good as an independent multi-start fit of the same model and
# metric in scipy (tests/gonio/independent_fit.py), both printed; --model all's table; the page;
# the fitted material renders and audits; a MERL table written by numpy and a real RGL-EPFL file
# are read; refused input.
. "$(dirname "$0")/lib.bash"
HERE=$(cd "$(dirname "$0")/.." && pwd)
DATA=$HERE/data/gonio

for name in acryl_blue krylon_blue; do
  "$SPAX" fit-brdf "$DATA/$name.astm" -o "$T/$name.spax" --report "$T/$name.json" --html "$T/$name.html" --quiet || fail "fit-brdf $name"
  json_check "$T/$name.json" 'j["model"] == "ward-gm" and j["fresnel"] == "none" and j["points"] == 1439 and j["bands"][0] == 400 and len(j["bands"]) == 31 and len(j["rel_rmse_per_band"]) == 31 and len(j["params"]["kd"]) == 31 and "eps = 0.01" in j["metric"]'
  "$PY" "$HERE/gonio/independent_fit.py" "$DATA/$name.astm" >"$T/$name.scipy.json" || fail "the independent fit of $name"
  "$PY" - "$T/$name.json" "$T/$name.scipy.json" "$name" <<'PY' || fail "$name: spax's fit is worse than scipy's"
import json, sys
s, r = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print(f"{sys.argv[3]}: ward-gm relative RMSE spax {s['rel_rmse']:.6f} (alpha {s['params']['alpha_x']:.4f}, {s['params']['alpha_y']:.4f}), "
      f"scipy multi-start {r['rel_rmse']:.6f} (alpha {r['alpha_x']:.4f}, {r['alpha_y']:.4f})")
assert s["rel_rmse"] <= r["rel_rmse"] * (1 + 1e-6), (s["rel_rmse"], r["rel_rmse"])
PY
  grep -q "<svg" "$T/$name.html" || fail "$name.html has no plot"
done

"$SPAX" fit-brdf "$DATA/krylon_blue.astm" -o "$T/all.spax" --model all --report "$T/all.json" >"$T/all.log" || fail "fit-brdf --model all"
json_check "$T/all.json" 'len(j["models"]) == 7 and j["rel_rmse"] == min(m["rel_rmse"] for m in j["models"]) and {m["model"] for m in j["models"]} == {"ward-gm", "ward-duer", "ward", "blinn-phong"}'
grep -q "blinn-phong: relative RMSE" "$T/all.log" || fail "--model all prints no table"
"$SPAX" fit-brdf "$DATA/acryl_blue.astm" -o "$T/iso.spax" --isotropic --fresnel schlick --report "$T/iso.json" --quiet || fail "--isotropic"
json_check "$T/iso.json" 'j["isotropic"] and j["params"]["alpha_x"] == j["params"]["alpha_y"] and j["fresnel"] == "schlick"'

# The fit is a material like any other.
"$SPAX" info "$T/krylon_blue.spax" >/dev/null || fail "spax info of the fit"
"$SPAX" render "$T/krylon_blue.spax" --illuminant D65 --light dir:30,0 --view 30,180 --size 64x64 -o "$T/k.png" --quiet || fail "render the fit"
"$SPAX" audit "$T/krylon_blue.spax" --illuminants A,D65,F11 --size 64x64 -o "$T/audit" --quiet || fail "audit the fit"
json_check "$T/audit/audit.json" 'len(j["illuminants"]) == 3 and j["illuminants"][0]["deltaE00"]["mean"] > 0'

# A MERL table made in numpy from a Lambertian (ρ = 0.5, 0.4, 0.3): read, fitted to kd = ρ.
"$PY" - "$T/lambert.binary" <<'PY' || fail "writing a MERL table"
import sys, numpy as np
v = np.empty((3, 90, 90, 180))
for c, rho in enumerate((0.5, 0.4, 0.3)):
    v[c] = rho / np.pi / (1.0, 1.15, 1.66)[c] * 1500
with open(sys.argv[1], "wb") as f:
    np.array([90, 90, 180], np.int32).tofile(f); v.tofile(f)
PY
"$SPAX" fit-brdf "$T/lambert.binary" -o "$T/lambert.spax" --report "$T/lambert.json" --html "$T/lambert.html" --quiet || fail "fit-brdf of a MERL table"
grep -q "<circle" "$T/lambert.html" || fail "the MERL fit's page plots no measured values in the plane"
json_check "$T/lambert.json" 'j["format"] == "merl" and j["bands"] == ["R", "G", "B"] and all(abs(k - r) < 1e-9 for k, r in zip(j["params"]["kd"], (0.5, 0.4, 0.3))) and j["rel_rmse"] < 1e-9'

# A real RGL-EPFL measurement (white paper): read, sampled, fitted.
"$SPAX" fit-brdf "$DATA/paper_white_rgb.bsdf" -o "$T/paper.spax" --report "$T/paper.json" --quiet || fail "fit-brdf of an RGL file"
json_check "$T/paper.json" 'j["format"] == "rgl-epfl" and j["points"] == 10421 and j["bands"] == ["R", "G", "B"] and 0 < j["rel_rmse"] < 1 and j["model"] == "ward-gm"'
# The same measurement as a spectral RGL file (fields spectra and wavelengths, written here in
# numpy with its channels as bands at 450, 550, 650 nm in reverse order): the same fit, per band.
"$PY" - "$DATA/paper_white_rgb.bsdf" "$T/paper_spec.bsdf" <<'PY' || fail "writing a spectral RGL file"
import sys, struct, numpy as np
b = open(sys.argv[1], "rb").read(); n, = struct.unpack("<I", b[14:18]); p = 18; fields = []
for _ in range(n):
    nl, = struct.unpack("<H", b[p:p + 2]); p += 2; name = b[p:p + nl].decode(); p += nl
    nd, dt = struct.unpack("<HB", b[p:p + 3]); p += 3; off, = struct.unpack("<Q", b[p:p + 8]); p += 8
    shape = struct.unpack("<" + "Q" * nd, b[p:p + 8 * nd]); p += 8 * nd
    size = int(np.prod(shape)) * {1: 1, 5: 2, 10: 4}[dt]
    fields.append([name, dt, shape, b[off:off + size]])
out = []
for name, dt, shape, data in fields:
    if name == "rgb":
        a = np.frombuffer(data, np.float32).reshape(shape)[:, :, ::-1]  # R G B as bands at 650, 550, 450 nm, ascending
        out += [["spectra", dt, shape, np.ascontiguousarray(a).tobytes()], ["wavelengths", 10, (3,), np.array([450, 550, 650], np.float32).tobytes()]]
    else:
        out.append([name, dt, shape, data])
header = 18 + sum(2 + len(f[0]) + 2 + 1 + 8 + 8 * len(f[2]) for f in out)
blob, table, off = b"", b"", header
for name, dt, shape, data in out:
    table += struct.pack("<H", len(name)) + name.encode() + struct.pack("<HBQ", len(shape), dt, off) + struct.pack("<" + "Q" * len(shape), *shape)
    blob += data; off += len(data)
open(sys.argv[2], "wb").write(b"tensor_file\0" + bytes([1, 0]) + struct.pack("<I", len(out)) + table + blob)
PY
"$SPAX" fit-brdf "$T/paper_spec.bsdf" -o "$T/paper_spec.spax" --report "$T/paper_spec.json" --quiet || fail "fit-brdf of a spectral RGL file"
"$PY" - "$T/paper.json" "$T/paper_spec.json" <<'PY' || fail "the spectral RGL file's fit differs from the RGB one's"
import json, sys
rgb, spec = (json.load(open(p)) for p in sys.argv[1:3])
assert spec["bands"] == [450, 550, 650] and abs(spec["rel_rmse"] - rgb["rel_rmse"]) < 1e-9 * rgb["rel_rmse"], (spec["bands"], spec["rel_rmse"], rgb["rel_rmse"])
assert all(abs(a - b) < 1e-9 for a, b in zip(spec["params"]["kd"], rgb["params"]["kd"][::-1]))
PY
head -c 700 "$DATA/paper_white_rgb.bsdf" >"$T/cut_rgb.bsdf"
expect_error 2 "cut_rgb.bsdf: field '.*' at offset [0-9]+ .* runs past the end of the file" -- "$SPAX" fit-brdf "$T/cut_rgb.bsdf" -o "$T/x.spax"

# Refused input: the file and the line or offset, exit 2, nothing written.
printf 'VARS theta_i,phi_i,theta_s,phi_s,500nm\n0.5,0,0.5\n' >"$T/short.astm"
expect_error 2 "short.astm:2: 3 values, but VARS names 5 columns" -- "$SPAX" fit-brdf "$T/short.astm" -o "$T/x.spax"
printf 'VARS theta_i,phi_i,theta_s,phi_s,500nm\n0.5,0,0.5,3,-1\n' >"$T/neg.astm"
expect_error 2 "neg.astm:2: 500nm: BRDF -1 is negative" -- "$SPAX" fit-brdf "$T/neg.astm" -o "$T/x.spax"
printf 'VARS theta_i,phi_i,theta_s,phi_s,500nm\n2.0,0,0.5,3,1\n' >"$T/out.astm"
expect_error 2 "out.astm:2: theta_i 2, theta_s 0.5: a direction outside the hemisphere" -- "$SPAX" fit-brdf "$T/out.astm" -o "$T/x.spax"
head -c 4000 "$T/lambert.binary" >"$T/cut.binary"
expect_error 2 "cut.binary: 4000 bytes, not the 34992012 of a MERL table" -- "$SPAX" fit-brdf "$T/cut.binary" -o "$T/x.spax"
expect_error 2 "--model 'phong': use ward-gm, ward-duer, ward, blinn-phong or all" -- "$SPAX" fit-brdf "$DATA/acryl_blue.astm" -o "$T/x.spax" --model phong
expect_error 2 "--fresnel schlick applies to the Ward models" -- "$SPAX" fit-brdf "$DATA/acryl_blue.astm" -o "$T/x.spax" --model blinn-phong --fresnel schlick
[ ! -e "$T/x.spax" ] || fail "a refused fit left x.spax behind"
finish
