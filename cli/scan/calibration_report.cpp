#include "cli/scan/calibration_report.hpp"

#include <cstdio>

#include "formats/capture/capture_manifest.hpp"

namespace spax::cli {
namespace {

void pose_change_json(Json& j, const PoseChange& c) {
  j.begin_object().key("id").value(c.id).key("position_mm").value(c.position_mm).key("rotation_deg").value(c.rotation_deg);
  j.key("focal_rel").value(c.focal_rel).key("cx_px").value(c.cx_px).key("cy_px").value(c.cy_px).end_object();
}

void against_json(Json& j, const DeviceDifference& d) {
  j.begin_object();
  j.key("camera_position_mm_max").value(d.camera_position_mm_max()).key("camera_rotation_deg_max").value(d.camera_rotation_deg_max());
  j.key("projector_position_mm").value(d.projector_position_mm_max()).key("projector_rotation_deg").value(d.projector_rotation_deg_max());
  j.key("focal_rel_max").value(d.focal_rel_max());
  j.key("turntable_axis_tilt_deg").value(d.axis_tilt_deg).key("turntable_axis_offset_mm").value(d.axis_offset_mm).key("turntable_angle_deg_max").value(d.angle_max_deg);
  j.key("cameras").begin_array();
  for (const PoseChange& c : d.cameras) pose_change_json(j, c);
  j.end_array().key("projector").begin_array();
  pose_change_json(j, d.projector);
  for (const PoseChange& c : d.projector_positions) pose_change_json(j, c);
  j.end_array().end_object();
}

// The change from the nominal device and, for a simulated capture, both devices' distance from
// the truth: what every self-calibration reports.
void changes_json(Json& j, const DeviceDifference& change, const Capture& calibrated, const Capture& nominal, const std::optional<Capture>& truth) {
  j.key("change_from_nominal");
  against_json(j, change);
  if (truth) {
    j.key("against_truth");
    against_json(j, device_difference(*truth, calibrated));
    j.key("nominal_against_truth");
    against_json(j, device_difference(*truth, nominal));
  }
}

void print_against_truth(const Capture& calibrated, const Capture& nominal, const std::optional<Capture>& truth) {
  if (!truth) return;
  const DeviceDifference d = device_difference(*truth, calibrated), n = device_difference(*truth, nominal);
  std::printf("  against the truth: cameras within %.3f mm and %.4f°, projector %.3f mm and %.4f°, focal lengths %.4f %% (the nominal device: %.3f mm, %.4f°, %.3f mm, %.4f°, %.4f %%)\n",
              d.camera_position_mm_max(), d.camera_rotation_deg_max(), d.projector_position_mm_max(), d.projector_rotation_deg_max(), 100 * d.focal_rel_max(),
              n.camera_position_mm_max(), n.camera_rotation_deg_max(), n.projector_position_mm_max(), n.projector_rotation_deg_max(), 100 * n.focal_rel_max());
}

// A turntable's axis and angles against the truth's: as aligned, and as the manifest has them.
std::pair<DeviceDifference, DeviceDifference> turntable_against_truth(const TurntableAlignment& t, const Capture& nominal, const Capture& truth) {
  Capture aligned = truth, stated = truth;
  aligned.turntable_axis = t.axis, aligned.turntable_deg = t.angles_deg;
  stated.turntable_axis = nominal.turntable_axis, stated.turntable_deg = nominal.turntable_deg;
  return {device_difference(truth, aligned), device_difference(truth, stated)};
}

}  // namespace

std::optional<Capture> read_true_device(const std::filesystem::path& manifest) {
  const std::filesystem::path truth = manifest.parent_path() / "truth" / "manifest.xml";
  if (!std::filesystem::exists(truth)) return std::nullopt;
  return read_capture_manifest(truth);
}

void calibration_report_json(Json& j, const DeviceCalibration& c, const Capture& nominal, const std::optional<Capture>& truth) {
  j.begin_object();
  j.key("markers_dictionary").value(c.capture.marker_dictionary);
  j.key("marker_corners").value(static_cast<double>(c.marker_corners));
  j.key("structured_light_correspondences").value(static_cast<double>(c.correspondences));
  j.key("structured_light_dropped").value(static_cast<double>(c.correspondences_dropped));
  j.key("reprojection_rms_px").begin_object().key("markers").value(c.marker_rms_px).key("markers_nominal").value(c.marker_rms_nominal_px);
  j.key("structured_light_projector_px").value(c.structured_light_rms_px).end_object();
  j.key("iterations").value(c.iterations);
  j.key("seconds").begin_object().key("detection").value(c.detection_s).key("adjustment").value(c.adjustment_s).end_object();
  j.key("views").begin_array();
  for (const DeviceCalibration::View& v : c.views)
    j.begin_object().key("camera").value(v.camera).key("step").value(static_cast<double>(v.step)).key("markers").value(static_cast<double>(v.markers))
        .key("marker_rms_px").value(v.marker_rms_px).end_object();
  j.end_array();
  changes_json(j, c.change, c.capture, nominal, truth);
  j.end_object();
}

void adjustment_report_json(Json& j, const StructuredLightAdjustment& a, const Capture& nominal, const std::optional<Capture>& truth) {
  j.begin_object();
  j.key("points").value(static_cast<double>(a.points)).key("multi_camera_points").value(static_cast<double>(a.multi_camera_points));
  j.key("observations").value(static_cast<double>(a.observations)).key("dropped").value(static_cast<double>(a.dropped));
  j.key("reprojection_rms_px").begin_object().key("adjusted").value(a.rms_px).key("nominal").value(a.rms_nominal_px).end_object();
  j.key("kept_nominal").value(a.kept_nominal).key("iterations").value(a.iterations);
  j.key("seconds").begin_object().key("decoding").value(a.decode_s).key("adjustment").value(a.adjustment_s).end_object();
  changes_json(j, a.change, a.capture, nominal, truth);
  j.end_object();
}

void print_adjustment_summary(const StructuredLightAdjustment& a, const Capture& nominal, const std::optional<Capture>& truth) {
  std::printf("device adjusted to its structured light: %zu points (%zu seen by two cameras or more), %zu camera observations (%zu dropped); RMS %.3f px (%.2f px with the nominal device)\n",
              a.points, a.multi_camera_points, a.observations, a.dropped, a.rms_px, a.rms_nominal_px);
  if (a.kept_nominal) std::printf("  the manifest's geometry explains the light as well: kept as it is\n");
  print_against_truth(a.capture, nominal, truth);
}

void turntable_report_json(Json& j, const TurntableAlignment& t, const Capture& nominal, const std::optional<Capture>& truth) {
  j.begin_object().key("kept_nominal").value(t.kept_nominal).key("pairs").value(static_cast<double>(t.pairs));
  j.key("misfit_mm").begin_object().key("aligned").value(t.misfit_mm).key("nominal").value(t.misfit_nominal_mm).end_object();
  j.key("support_shift_mm").value(t.shift.norm()).key("support_points").value(static_cast<double>(t.support_points));
  j.key("seconds").value(t.seconds);
  if (truth) {
    const auto [a, n] = turntable_against_truth(t, nominal, *truth);
    j.key("against_truth").begin_object().key("axis_tilt_deg").value(a.axis_tilt_deg).key("axis_offset_mm").value(a.axis_offset_mm).key("angle_deg_max").value(a.angle_max_deg).end_object();
    j.key("nominal_against_truth").begin_object().key("axis_tilt_deg").value(n.axis_tilt_deg).key("axis_offset_mm").value(n.axis_offset_mm).key("angle_deg_max").value(n.angle_max_deg).end_object();
  }
  j.end_object();
}

void print_turntable_summary(const TurntableAlignment& t, const Capture& nominal, const std::optional<Capture>& truth) {
  std::printf("turntable aligned to the steps' clouds: mean misfit %.4f mm over %zu pairs (%.4f mm with the nominal turntable)%s\n", t.misfit_mm, t.pairs,
              t.misfit_nominal_mm, t.kept_nominal ? "; the nominal kept" : "");
  if (truth) {
    const auto [a, n] = turntable_against_truth(t, nominal, *truth);
    std::printf("  against the truth: axis tilt %.4f°, offset %.4f mm, angles within %.4f° (the nominal: %.4f°, %.4f mm, %.4f°)\n", a.axis_tilt_deg, a.axis_offset_mm,
                a.angle_max_deg, n.axis_tilt_deg, n.axis_offset_mm, n.angle_max_deg);
  }
}

void print_calibration_summary(const DeviceCalibration& c, const Capture& nominal, const std::optional<Capture>& truth) {
  std::printf("calibration: %zu marker corners in %zu views, %zu Gray-code pairs (%zu dropped); RMS %.3f px on the markers (%.2f px with the nominal device), %.3f projector px on the structured light\n",
              c.marker_corners, c.views.size(), c.correspondences, c.correspondences_dropped, c.marker_rms_px, c.marker_rms_nominal_px, c.structured_light_rms_px);
  std::printf("  changed from the nominal device: cameras up to %.3f mm and %.4f°, projector %.3f mm and %.4f°, focal lengths up to %.3f %%\n",
              c.change.camera_position_mm_max(), c.change.camera_rotation_deg_max(), c.change.projector_position_mm_max(), c.change.projector_rotation_deg_max(),
              100 * c.change.focal_rel_max());
  print_against_truth(c.capture, nominal, truth);
}

}  // namespace spax::cli
