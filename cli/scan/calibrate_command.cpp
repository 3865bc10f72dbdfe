// `spax calibrate CAPTURE -o CALIBRATED.xml [--report CAL.json]`: the device's geometry from its
// own frames (fit/calibration/device_calibration), written as a manifest that scans like the original.
#include <iostream>

#include "cli/args.hpp"
#include "cli/scan/calibration_report.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "cli/scan/scan_report.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "render/device/device_tolerance.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kCalibrateHelp =
    "usage: spax calibrate CAPTURE -o CALIBRATED.xml [--report CAL.json] [--tolerance MM,DEG[,FRACTION]] [--threads N] [--quiet]\n\n"
    "Self-calibrates the capture's device from its own frames: the holder's ArUco markers (the\n"
    "dictionary and layout in <markers>) are found in every camera and turntable step by OpenCV,\n"
    "each camera gets a first pose from them (PnP), then Ceres adjusts every camera's intrinsics\n"
    "(focal length, principal point, k1, k2) and pose, the turntable's axis and angles and the\n"
    "projector's pose and intrinsics to the marker corners and the decoded Gray-code pairs (each\n"
    "projector pixel on its camera pixel's epipolar line), with Huber losses and priors from the\n"
    "device's tolerance (--tolerance, default 2,1,0.01: poses within about 2 mm and 1°, focal lengths\n"
    "and principal points within 1 %), which hold what one marker plane cannot pin near the nominal\n"
    "device. CALIBRATED.xml is the\n"
    "manifest with that geometry; its frames stay where they are (spax scan CALIBRATED.xml\n"
    "--no-calibrate scans with it). --report writes the changes from the nominal device, the RMS\n"
    "reprojection errors and, for a simulated capture with truth/manifest.xml, the errors against it.\n"
    "CAPTURE is a capture folder or a manifest file. Fails (exit 2, CALIBRATED.xml not written) when\n"
    "a camera sees too few markers, the nominal device is too far from what the markers show, or the\n"
    "adjustment does not converge.\n";

}  // namespace

int run_calibrate(const std::vector<std::string>& argv) {
  const Args args(argv, 2, {output_option("-o", OutputKind::File), output_option("--report", OutputKind::File), {"--tolerance", true}, {"--threads", true},
                   {"--quiet", false}},
                  "spax calibrate");
  if (args.help()) return std::cout << kCalibrateHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax calibrate: give one capture (spax calibrate CAPTURE -o CALIBRATED.xml)");
  const std::filesystem::path manifest = manifest_path(args.positional()[0]), out = args.required("-o");
  apply_threads(args);
  const Capture nominal = read_capture_manifest(manifest);
  const std::filesystem::path frames = frames_folder(manifest, nominal);
  const std::optional<Capture> truth = read_true_device(manifest);
  Progress progress("calibrate", args.flag("--quiet"));
  DeviceCalibrationOptions options;
  if (auto tolerance = args.get("--tolerance")) {
    options.tolerance = parse_device_tolerance(*tolerance, "--tolerance");
    const DeviceTolerance& t = options.tolerance;
    if (t.position_mm <= 0 || t.rotation_deg <= 0 || t.intrinsics <= 0)
      throw InputError("--tolerance '" + *tolerance + "': every part must be above 0 (they are the priors' σ; a device is never exact)");
  }
  options.progress = [&](double f) { progress.update(f); };
  DeviceCalibration cal = calibrate_device(nominal, [&](std::size_t i) { return read_capture_frame(frames, nominal, i); }, options);
  // The frames are found from wherever the calibrated manifest is written.
  const std::filesystem::path out_folder = std::filesystem::absolute(out).parent_path();
  const std::filesystem::path relative = std::filesystem::relative(std::filesystem::absolute(frames), out_folder);
  cal.capture.frames_folder = relative == "." ? "" : relative.generic_string();
  if (!nominal.truth.empty()) cal.capture.truth = std::filesystem::relative(std::filesystem::absolute(manifest.parent_path() / nominal.truth), out_folder).generic_string();
  write_capture_manifest(out, cal.capture);
  if (auto report = args.get("--report")) {
    Json j;
    calibration_report_json(j, cal, nominal, truth);
    write_file_atomically(*report, j.str() + "\n");
  }
  if (!args.flag("--quiet")) {
    print_calibration_summary(cal, nominal, truth);
    std::printf("%s: the calibrated device\n", out.string().c_str());
  }
  return 0;
}

}  // namespace spax::cli
