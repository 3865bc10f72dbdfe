// `spax hdr merge IMG... --exposure-times T... [--response ...] -o OUT.exr`: brackets of a
// photograph → one linear HDR image; `spax hdr CAPTURE -o DIR`: a capture → calibrated frames.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>

#include "cli/args.hpp"
#include "cli/photos/bracket_merge.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/progress.hpp"
#include "fit/frames/capture_calibration.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "formats/images/image_input.hpp"
#include "formats/images/photo_input.hpp"
#include "formats/spectra/colour_matrix.hpp"
#include "spectral/chromatic_adaptation.hpp"
#include "spectral/rgb_space.hpp"
#include "formats/base/json.hpp"
#include "formats/material/spectral_exr.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/camera/camera_response.hpp"
#include "spectral/error.hpp"
#include "spectral/camera/hdr_merge.hpp"

namespace spax::cli {
namespace {

const char* kMergeHelp =
    "usage: spax hdr merge IMG... [--exposure-times T...] [--response linear|debevec]\n"
    "                      [--response-out CURVE.csv] [--colour-matrix M.csv [--colour xyz|srgb]] [--quiet] -o OUT.exr\n\n"
    "Merges exposure brackets, in any order of exposure, into one linear HDR image: channel Y, or\n"
    "R, G, B. Photographs: PNG (8/16-bit), and through OpenImageIO JPEG, TIFF, camera raw and DNG\n"
    "and the other integer formats it reads. Without --exposure-times each image's EXIF exposure\n"
    "time is read (scaled by aperture and ISO where they differ from the first image's).\n"
    "--response linear takes the values as linear (the default for raw and 16-bit images); debevec\n"
    "(the default for 8-bit images) recovers the camera's response from the brackets first\n"
    "(Debevec & Malik 1997, with the curve strictly increasing by constraint). Each pixel's exposure\n"
    "is the one whose predicted values through the curve are nearest the observed ones (least\n"
    "squares in grey levels). Values within 1 % of 0 or of the maximum never count. OUT.exr holds\n"
    "linear camera values (its header says so, and where the times came from). CURVE.csv: a\n"
    "header, then one row per pixel value, value,g (grey) or value,g_r,g_g,g_b, g the natural log\n"
    "of the exposure in OUT.exr's units that gives that value. --colour-matrix M.csv (spax color\n"
    "calibrate's) makes OUT.exr calibrated CIE 1931 XYZ (--colour xyz, the default) or linear sRGB\n"
    "(--colour srgb, adapted from the matrix's white to D65 by Bradford). --quiet prints nothing.\n";

// The per-channel planes of an interleaved image.
// The merged camera values through a colour matrix: CIE 1931 XYZ (Y = 100 for the chart's
// white, in the merge's exposure scale), or linear sRGB (XYZ adapted from the matrix's white to
// D65 by Bradford, white at 1). Returns what the values are, for the EXR header.
std::string apply_colour_matrix(ChannelImage& image, const ColourMatrix& m, bool srgb) {
  const std::size_t n = image.width * image.height, c = image.channels.size();
  Eigen::Matrix3d to_rgb = Eigen::Matrix3d::Identity();
  const RgbSpace& space = RgbSpace::by_name("srgb");
  if (srgb) to_rgb = space.from_xyz * adaptation_matrix(AdaptationMethod::Bradford, m.white / 100, space.to_xyz * Eigen::Vector3d::Ones()) / 100;
  std::vector<float> out(n * 3);
  for (std::size_t p = 0; p < n; ++p) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(c));
    for (std::size_t k = 0; k < c; ++k) v[static_cast<Eigen::Index>(k)] = image.values[p * c + k];
    const Eigen::Vector3d x = to_rgb * (m.matrix * v);
    for (int k = 0; k < 3; ++k) out[p * 3 + static_cast<std::size_t>(k)] = static_cast<float>(x[k]);
  }
  image.values = std::move(out);
  image.channels = srgb ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"X", "Y", "Z"};
  return srgb ? "linear sRGB (D65 white at 1, Bradford from the matrix's " + m.illuminant + ")" : "CIE 1931 XYZ (white of " + m.illuminant + " at Y = 100)";
}

int run_merge(const std::vector<std::string>& argv) {
  const Args args(argv, 3, {{"--exposure-times", true, 1000}, {"--response", true}, {"--colour-matrix", true}, {"--colour", true}, output_option("--response-out", OutputKind::File), output_option("-o", OutputKind::File), {"--quiet", false}}, "spax hdr merge");
  if (args.help()) return std::cout << kMergeHelp, 0;
  const std::filesystem::path out = args.required("-o");
  const std::vector<std::string>& given = args.positional();
  if (given.size() < 2) throw InputError("spax hdr merge: give at least two bracketed images (see --help)");
  std::string method = args.get_or("--response", "");
  if (method == "robertson")
    throw InputError("--response robertson was removed: without a smoothness term its alternation cannot choose among the curves that "
                     "brackets of one exposure ratio fit equally well, and drifts; use debevec");
  if (!method.empty() && method != "linear" && method != "debevec") throw InputError("--response '" + method + "': use linear or debevec");

  std::optional<ColourMatrix> colour;
  const std::string colour_out = args.get_or("--colour", "xyz");
  if (colour_out != "xyz" && colour_out != "srgb") throw InputError("--colour '" + colour_out + "': use xyz or srgb");
  if (auto m = args.get("--colour-matrix")) colour = read_colour_matrix(*m);
  else if (args.get("--colour")) throw InputError("--colour applies with --colour-matrix");

  std::optional<std::vector<double>> given_times;
  if (args.get("--exposure-times")) {
    given_times.emplace();
    for (const std::string& t : args.values("--exposure-times")) given_times->push_back(parse_real(t, "--exposure-times"));
  }
  BracketMerge merge = merge_bracket(given, given_times, method);
  if (colour && static_cast<std::size_t>(colour->matrix.cols()) != merge.image.channels.size())
    throw InputError(*args.get("--colour-matrix") + ": " + std::to_string(colour->matrix.cols()) + " bands, but the images have " +
                     std::to_string(merge.image.channels.size()) + " channel(s)");
  ChannelImage& merged = merge.image;
  const std::vector<CameraResponse>& curves = merge.curves;
  const std::vector<std::string>& files = merge.files;
  const std::vector<double>& times = merge.times;
  const std::string& time_source = merge.time_source;
  const std::size_t channels = merged.channels.size(), levels = curves.front().g.size(), unusable = merge.unusable;
  const bool raw = merge.raw;
  method = merge.method;
  if (auto curve_path = args.get("--response-out")) {
    std::string csv = channels == 1 ? "value,g\n" : "value,g_r,g_g,g_b\n";
    for (std::size_t z = 0; z < levels; ++z) {
      csv += std::to_string(z);
      for (const CameraResponse& r : curves) csv.append(",").append(detail::shortest_number(r.g[z]));
      csv += "\n";
    }
    write_file_atomically(*curve_path, csv);
  }
  std::string values = std::string(raw ? "linear camera RGB from raw" : "linear camera values") + " (no colour matrix), exposure per unit time";
  if (colour) {
    values = apply_colour_matrix(merged, *colour, colour_out == "srgb") + " through " + *args.get("--colour-matrix") + ", exposure per unit time";
  }
  merged.attributes = {{"spax:values", values}, {"spax:response", method}, {"spax:exposure_times", time_source}};
  write_channel_exr(out, merged);
  if (args.flag("--quiet")) return 0;
  if (time_source != "--exposure-times") {
    std::cout << "exposure times from " << time_source << ":";
    for (std::size_t i = 0; i < files.size(); ++i) std::cout << " " << std::filesystem::path(files[i]).filename().string() << " " << format_number(times[i]);
    std::cout << "\n";
  }
  std::cout << "merged " << files.size() << " exposures of " << merged.width << "x" << merged.height << " (" << method << " response) into "
            << out.string();
  if (unusable) std::cout << "; " << unusable << " pixels clipped or black in every image (bounds)";
  std::cout << "\n";
  return 0;
}

const char* kCaptureHelp =
    "usage: spax hdr CAPTURE -o DIR [--quiet]\n\n"
    "Turns a capture folder into calibrated HDR frames: the exposures of each (camera, turntable\n"
    "step, light, filter) are merged with the sensor's noise model after subtracting the dark\n"
    "frames' level, divided by the camera's fall-off, and scaled by the reflectance standards in\n"
    "view so a lit frame reads the radiance relative to a white diffuser facing the light at\n"
    "400 mm (a Lambertian surface of reflectance r reads r cos(theta_i) (400 mm / d)^2). Pattern\n"
    "frames stay in photo-electrons per second. DIR gets frames/NAME.exr (channels value,\n"
    "variance, flags: 1 clipped in every exposure, 2 at the ADC floor, 4 some exposures dropped),\n"
    "frames.csv (what each frame is) and calibration.json (dark levels, every frame's scale and\n"
    "band correction, each standard's reading, and the gain and read noise estimated by photon\n"
    "transfer for cameras whose <sensor> leaves them out). A camera that sees no standard whole takes the\n"
    "scale of the one that saw most under the same light, times their predicted band ratio.\n";

void write_calibration_json(const std::filesystem::path& path, const CaptureCalibration& cal) {
  Json j;
  j.begin_object().key("dark_levels").begin_array();
  for (const auto& d : cal.dark_levels)
    j.begin_object().key("camera").value(d.camera).key("exposure_s").value(d.exposure_s).key("mean_dn").value(d.mean_dn)
        .key("model_dn").value(d.model_dn).key("frames").value(static_cast<double>(d.frames)).end_object();
  j.end_array().key("noise_estimates").begin_array();
  for (const auto& e : cal.noise_estimates)
    j.begin_object().key("camera").value(e.camera).key("gain_e_per_dn").value(e.gain).key("read_noise_e").value(e.read_noise)
        .key("pixels").value(static_cast<double>(e.pixels)).end_object();
  j.end_array().key("standards").begin_array();
  for (const auto& s : cal.standards)
    j.begin_object().key("id").value(s.id).key("frames").value(static_cast<double>(s.frames)).key("relative_error").value(s.relative_error).end_object();
  j.end_array().key("frames").begin_array();
  for (const CalibratedFrame& f : cal.frames) {
    j.begin_object().key("name").value(calibrated_frame_name(f)).key("calibrated").value(f.calibrated);
    if (f.calibrated) {
      j.key("scale_e_per_s").value(f.scale).key("scale_from").value(f.scale_from.empty() ? f.camera : f.scale_from);
      if (std::isfinite(f.band_correction)) j.key("band_correction").value(f.band_correction);
      j.key("standards").begin_array();
      for (const StandardReading& r : f.standards)
        j.begin_object().key("id").value(r.id).key("pixels").value(static_cast<double>(r.pixels)).key("reference").value(r.reference)
            .key("measured").value(r.measured).end_object();
      j.end_array();
    }
    j.end_object();
  }
  j.end_array().end_object();
  write_file_atomically(path, j.str() + "\n");
}

int run_capture_hdr(const std::vector<std::string>& argv) {
  const Args args(argv, 2, {output_option("-o", OutputKind::NewFolder), {"--quiet", false}}, "spax hdr");
  if (args.help()) return std::cout << kCaptureHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax hdr: give one capture folder (spax hdr CAPTURE -o DIR)");
  const std::filesystem::path in = args.positional()[0], out = args.required("-o");
  const Capture capture = read_capture_manifest(in / "manifest.xml");
  auto read = [&](std::size_t i) { return read_capture_frame(in, capture, i); };
  Progress progress("calibrating " + std::to_string(capture.frames.size()) + " frames", args.flag("--quiet"));
  const CaptureCalibration cal = calibrate_capture(capture, read, [&](double f) { progress.update(f); });

  AtomicFolder folder(out);
  std::filesystem::create_directories(folder.path() / "frames");
  std::string csv = "name,camera,step,light,filter,pattern,unit,exposures,scale_e_per_s,scale_from,band_correction\n";
  for (const CalibratedFrame& f : cal.frames) {
    ChannelImage image{f.width, f.height, {"value", "variance", "flags"}, std::vector<float>(std::size_t(f.width) * f.height * 3)};
    for (std::size_t p = 0; p < f.value.size(); ++p)
      image.values[3 * p] = f.value[p], image.values[3 * p + 1] = f.variance[p], image.values[3 * p + 2] = f.flags[p];
    const std::string name = calibrated_frame_name(f);
    write_channel_exr(folder.path() / "frames" / (name + ".exr"), image);
    csv.append(name).append(",").append(f.camera).append(",").append(std::to_string(f.step)).append(",").append(f.light).append(",")
        .append(f.filter).append(",").append(std::to_string(f.pattern)).append(",").append(f.calibrated ? "white-diffuser" : "e-per-s")
        .append(",").append(std::to_string(f.sources.size())).append(",")
        .append(f.calibrated ? detail::shortest_number(f.scale) : "").append(",")
        .append(f.calibrated ? (f.scale_from.empty() ? f.camera : f.scale_from) : "").append(",")
        .append(std::isfinite(f.band_correction) ? detail::shortest_number(f.band_correction) : "").append("\n");
  }
  write_file_atomically(folder.path() / "frames.csv", csv);
  write_calibration_json(folder.path() / "calibration.json", cal);
  folder.commit();
  if (!args.flag("--quiet")) {
    std::size_t lit = 0;
    for (const CalibratedFrame& f : cal.frames) lit += f.calibrated;
    std::cout << out.string() << ": " << cal.frames.size() << " HDR frames (" << lit << " calibrated against the standards) from "
              << capture.frames.size() << " captured\n";
    for (const auto& s : cal.standards)
      std::cout << "  standard " << s.id << ": " << format_fixed(100 * s.relative_error, 2) << " % over " << s.frames << " frames\n";
  }
  return 0;
}

}  // namespace

int run_hdr(const std::vector<std::string>& argv) {
  if (argv.size() >= 3 && argv[2] == "merge") return run_merge(argv);
  if (argv.size() < 3) return std::cout << kCaptureHelp << "\n" << kMergeHelp, 2;
  if (argv[2] == "--help" || argv[2] == "-h") return std::cout << kCaptureHelp << "\n" << kMergeHelp, 0;
  return run_capture_hdr(argv);
}

}  // namespace spax::cli
