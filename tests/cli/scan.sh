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
json_check "$T/fit.json" 'sum(j["fit"]["lobes"].values()) == j["fit"]["fitted"] + j["fit"]["filled"] and min(j["fit"]["lobes"].values()) > 0'
# The highlights' colour against the simulated truth, region by region (issue 44): the matte
# terracotta gets no lobe, every glaze a neutral one (ks flat over the spectrum: the light's
# colour), the brushed brass a coloured one shaped like the truth's; no failed fits on the border.
"$PY" - "$T/m.spax" "$T/cap/truth.spax" "$(dirname "$0")/../format_spec" <<'PY' || fail "the scan's highlight colours"
import sys
import numpy as np
sys.path.insert(0, sys.argv[3])
from spec_reader import read_spax
_, scan = read_spax(sys.argv[1])
manifest, truth = read_spax(sys.argv[2])
names = {int(r.get("index")): r.get("name") for r in manifest.iter("region")}
ks, lobe, flag = scan["ks"].astype(float), scan["fit_lobe"][..., 0], scan["fit_flag"][..., 0]
h, w = ks.shape[:2]
th, tw = truth["regions"].shape[:2]
# The truth's texel nearest each scanned one (both span the tile; the scan's centres 1 mm apart).
ty = np.clip(np.rint((np.arange(h) + 0.5) / h * th - 0.5).astype(int), 0, th - 1)
tx = np.clip(np.rint((np.arange(w) + 0.5) / w * tw - 0.5).astype(int), 0, tw - 1)
region = truth["regions"][..., 0][np.ix_(ty, tx)]
true_ks = truth["ks"].astype(float)[np.ix_(ty, tx)]
mean = ks.mean(2)
cv = ks.std(2) / np.maximum(mean, 1e-12)
inner = np.zeros((h, w), bool)
inner[3:-3, 3:-3] = True  # texels whose footprint lies inside one region
for index, name in names.items():
    sel = (region == index) & inner
    if sel.sum() < 20:
        continue
    has = mean[sel] > 0.01
    print(name, sel.sum(), "lobes %.3f" % has.mean(), "CV median %.3f" % np.median(cv[sel][has]) if has.any() else "")
    if name == "terracotta":
        assert has.mean() < 0.05, (name, has.mean())
    elif name == "brushed-metal":
        assert has.mean() > 0.9 and np.median(cv[sel][has]) > 0.2, name
        shape = np.corrcoef(ks[sel][has].mean(0), true_ks[sel].mean(0))[0, 1]
        # 0.90 here: the reconstruction falls toward 0 beyond the outermost filters (400, 700 nm)
        assert shape > 0.85, (name, shape)
    else:  # 12 white LEDs leave some glaze texels no sample near the highlight: Lambert by BIC
        assert has.mean() > 0.6, name
        # At 96² the small manganese glaze (156 texels) shares a cluster with the dark brass and
        # takes its coloured lobe (in spax demo's 272² capture it is neutral): not checked here.
        if sel.sum() > 500:
            assert np.median(cv[sel][has]) < 0.01, name
border = np.ones((h, w), bool)
border[1:-1, 1:-1] = False
assert (flag[border] == 1).mean() < 0.05, ("failed fits on the border", (flag[border] == 1).mean())
PY
"$SPAX" info "$T/m.spax" >"$T/info" || fail "spax info"
for map in fit_residual fit_iterations fit_flag fit_cluster fit_lobe kd ks alpha phi f0 normal; do grep -q "$map" "$T/info" || fail "no $map map: $(cat "$T/info")"; done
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
