// What `spax calibrate`, `spax scan` and `spax geometry` report about a device's self-calibration: the JSON
// (changes from the nominal device, reprojection RMS, and the errors against a simulated
// capture's truth/manifest.xml when there is one) and a summary line.
#pragma once
#include <filesystem>
#include <optional>

#include "fit/calibration/device_calibration.hpp"
#include "fit/calibration/structured_light_adjustment.hpp"
#include "fit/calibration/turntable_alignment.hpp"
#include "formats/base/json.hpp"

namespace spax::cli {

// The true device of a simulated capture with tolerances (truth/manifest.xml beside the manifest).
std::optional<Capture> read_true_device(const std::filesystem::path& manifest);

// Writes the report as the value of the current key (or the whole document). With a truth, also
// how far the nominal device was from it.
void calibration_report_json(Json& j, const DeviceCalibration& calibration, const Capture& nominal, const std::optional<Capture>& truth);
void print_calibration_summary(const DeviceCalibration& calibration, const Capture& nominal, const std::optional<Capture>& truth);
// The same for a device adjusted to its structured light alone (a whole object without markers).
void adjustment_report_json(Json& j, const StructuredLightAdjustment& adjustment, const Capture& nominal, const std::optional<Capture>& truth);
void print_adjustment_summary(const StructuredLightAdjustment& adjustment, const Capture& nominal, const std::optional<Capture>& truth);
// And a turntable aligned to the object's steps.
void turntable_report_json(Json& j, const TurntableAlignment& alignment, const Capture& nominal, const std::optional<Capture>& truth);
void print_turntable_summary(const TurntableAlignment& alignment, const Capture& nominal, const std::optional<Capture>& truth);

}  // namespace spax::cli
