#!/usr/bin/env bash
# spax calibrate: a virtual device built to tolerances (2 mm, 1°, 1 %) with markers on its holder,
# calibrated from its own frames and judged against the virtual scanner's truth/manifest.xml;
# heights with the calibrated, the true and the nominal geometry; refused captures.
. "$(dirname "$0")/lib.bash"

"$SPAX" simulate --material builtin:tile --material-resolution 128 --resolution 192 --turntable-steps 2 --white-leds 4 --filtered-leds 0 \
  --device-tolerance 2,1 -o "$T/cap" --quiet || fail "simulate"
[ -f "$T/cap/truth/manifest.xml" ] || fail "no truth/manifest.xml"
grep -q '<markers dictionary="DICT_4X4_50">' "$T/cap/manifest.xml" || fail "manifest names no markers"
cmp -s "$T/cap/manifest.xml" "$T/cap/truth/manifest.xml" && fail "the nominal and true devices are the same"

"$SPAX" calibrate "$T/cap" -o "$T/cap/calibrated.xml" --report "$T/cal.json" >"$T/log" 2>&1 || fail "spax calibrate: $(cat "$T/log")"
grep -q "against the truth" "$T/log" || fail "summary: $(cat "$T/log")"
# Sensor noise on: corners to a tenth of a pixel or better; the structured light at its floor, the
# projector pixel's quantisation (1/√12 = 0.289 px).
json_check "$T/cal.json" "j['reprojection_rms_px']['markers'] < 0.3 and j['reprojection_rms_px']['markers_nominal'] > 3 * j['reprojection_rms_px']['markers']"
json_check "$T/cal.json" "0.25 < j['reprojection_rms_px']['structured_light_projector_px'] < 0.4"
# Every marker for the steep cameras; the 67.5° one sees them foreshortened to 1.3 px a cell at
# 192², and finds the nearer few.
json_check "$T/cal.json" "len(j['views']) == 8 and all(v['markers'] >= (3 if v['camera'] == 'cam3' else 11) for v in j['views'])"
# What the planar marker field pins down well: the projector's and the cameras' rotations, the
# turntable's axis and angles (positions along the optical axes are the planar field's blind spot:
# see docs/cli/calibrate.md).
json_check "$T/cal.json" "j['against_truth']['projector_rotation_deg'] < 0.5 * j['nominal_against_truth']['projector_rotation_deg']"
json_check "$T/cal.json" "j['against_truth']['turntable_axis_tilt_deg'] < 0.05 < j['nominal_against_truth']['turntable_axis_tilt_deg']"
json_check "$T/cal.json" "j['against_truth']['turntable_axis_offset_mm'] < 0.05 < j['nominal_against_truth']['turntable_axis_offset_mm']"
json_check "$T/cal.json" "j['against_truth']['turntable_angle_deg_max'] < 0.01 < j['nominal_against_truth']['turntable_angle_deg_max']"
json_check "$T/cal.json" "j['against_truth']['camera_rotation_deg_max'] < 0.5 * j['nominal_against_truth']['camera_rotation_deg_max']"
# The priors (the device's tolerance) keep what the plane cannot pin near the nominal device: no
# camera, nor the projector, ends further from the truth than the nominal one was.
json_check "$T/cal.json" "j['against_truth']['camera_position_mm_max'] < j['nominal_against_truth']['camera_position_mm_max']"
json_check "$T/cal.json" "j['against_truth']['projector_position_mm'] < j['nominal_against_truth']['projector_position_mm']"
json_check "$T/cal.json" "j['against_truth']['focal_rel_max'] < 0.5 * j['nominal_against_truth']['focal_rel_max']"

# Heights: the calibrated device close to the true one (within 10 % at the demo's 272²; at this
# test's 192² with 4 LEDs, seeds 1-3 gave 5-14 %: the relief's steep flanks turn sub-millimetre
# lateral differences into height differences); the nominal one far worse.
height() { "$SPAX" geometry "$@" -o "$T/h.exr" | sed -n 's/.*height RMSE \([0-9.]*\) mm.*/\1/p'; }
true_rmse=$(height "$T/cap/truth/manifest.xml" --no-calibrate)
calibrated=$(height "$T/cap")
from_file=$(height "$T/cap/calibrated.xml" --no-calibrate)
nominal=$(height "$T/cap" --no-calibrate)
echo "height RMSE: true device $true_rmse, calibrated $calibrated (from calibrated.xml $from_file), nominal $nominal mm"
"$PY" -c "import sys; t, c, f, n = map(float, sys.argv[1:]); assert c < 1.2 * t and f == c and n > 2 * t, (t, c, f, n)" \
  "$true_rmse" "$calibrated" "$from_file" "$nominal" || fail "heights: true $true_rmse, calibrated $calibrated, file $from_file, nominal $nominal"

# spax scan calibrates first and says so; --no-calibrate does not.
"$SPAX" scan "$T/cap" -o "$T/m.spax" --report "$T/scan.json" --pitch 2 --quiet || fail "scan"
json_check "$T/scan.json" "j['device_calibration']['reprojection_rms_px']['markers'] < 0.3"
"$SPAX" scan "$T/cap" -o "$T/n.spax" --report "$T/scan_n.json" --pitch 2 --no-calibrate --quiet || fail "scan --no-calibrate"
json_check "$T/scan_n.json" "'device_calibration' not in j"

# Refused: no markers, an unknown dictionary, a camera far from its nominal pose, markers that are
# not there; CALIBRATED.xml is never written.
"$SPAX" simulate --material builtin:tile --material-resolution 32 --resolution 16 --turntable-steps 1 --white-leds 1 --filtered-leds 0 \
  --projector off -o "$T/plain" --quiet
expect_error 2 "names no holder markers" -- "$SPAX" calibrate "$T/plain" -o "$T/x.xml"
bad() {  # bad NAME SED-EXPRESSION: a copy of the capture with its manifest edited
  mkdir -p "$T/$1" && ln -sf "$T"/cap/*.tif "$T/$1/" && sed "$2" "$T/cap/manifest.xml" >"$T/$1/manifest.xml"
}
bad dict 's/DICT_4X4_50/DICT_9X9_7/'
expect_error 2 "line [0-9]+: markers: marker dictionary 'DICT_9X9_7' is not one OpenCV defines" -- "$SPAX" calibrate "$T/dict" -o "$T/x.xml"
bad far '0,/t_mm="/s//t_mm="1/'  # cam0's x gains 100 mm
expect_error 2 "camera cam0, turntable step [01]: its markers put the camera [0-9.]+ mm" -- "$SPAX" calibrate "$T/far" -o "$T/x.xml"
bad ids 's/<marker id="\([0-9]*\)"/<marker id="4\1"/; s/DICT_4X4_50/DICT_4X4_1000/'  # the same bitmaps, other ids
expect_error 2 "camera cam0 sees at most 0 of the 12 DICT_4X4_1000 markers \(step 0: 0, step 1: 0\)" -- "$SPAX" calibrate "$T/ids" -o "$T/x.xml"
[ -e "$T/x.xml" ] && fail "a refused calibration wrote its output"
"$SPAX" simulate --material builtin:tile -o "$T/y" --device-tolerance 2,x --quiet 2>"$T/err" && fail "--device-tolerance 2,x accepted"
grep -q "is not a non-negative number" "$T/err" || fail "tolerance message: $(cat "$T/err")"
expect_error 2 "--tolerance '0,1': every part must be above 0" -- "$SPAX" calibrate "$T/cap" -o "$T/x.xml" --tolerance 0,1
finish
