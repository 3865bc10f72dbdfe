#!/usr/bin/env bash
# spax demo --object: the vase in the virtual dome, built to tolerances, scanned end to end (the
# device adjusted to its own light, the mesh, the Ward fit on its atlas) and judged against the
# truth. The figures it reached when this test was written (normal 0.85°, the rim's axis 1.25°,
# kd ΔE00 0.96, the mesh's shape 0.042 mm), each with a margin, and a page that shows the object.
. "$(dirname "$0")/lib.bash"
"$SPAX" demo --object -o "$T/demo" --quiet || fail "spax demo --object"
json_check "$T/demo/report.json" 'j["recovery"]["normal_deg_median"] < 1.2 and j["recovery"]["phi_deg_median_rim"] < 3 and j["recovery"]["kd_dE00_mean"] < 1.3'
json_check "$T/demo/report.json" 'j["recovery"]["texels"] > 5000 and j["recovery"]["far_texels"] < 0.01 * j["recovery"]["texels"]'
json_check "$T/demo/report.json" 'j["recovery"]["mesh_accuracy_aligned_mm"] < 0.1 and j["recovery"]["mesh_accuracy_mm"] < 0.5 and j["scan"]["object"]["mesh"]["closed"]'
json_check "$T/demo/report.json" 'not j["scan"]["object"]["device_adjustment"]["kept_nominal"] and j["scan"]["object"]["device_adjustment"]["rms_px"] < 0.1'
json_check "$T/demo/report.json" '1 < j["recovery"]["held_out_median_over_noise"] < 1.6 and j["held_out"]["samples"] > 10000 and j["recovery"]["view_de00_mean"] < 5'
for f in view_scan.png view_truth.png view_de00.png material.spax audit/index.html; do [ -s "$T/demo/$f" ] || fail "the demo wrote no $f"; done
grep -q 'src="view_scan.png"' "$T/demo/index.html" && grep -q 'src="view_de00.png"' "$T/demo/index.html" || fail "the page does not show the object"
"$SPAX" info "$T/demo/material.spax" | grep -q "object: a mesh of" || fail "the demo's material is not an object"
expect_error 2 "--object: the object demo fits the Ward model" -- "$SPAX" demo --object --model btf -o "$T/x"
[ -e "$T/x" ] && fail "a refused demo left an output"
finish
