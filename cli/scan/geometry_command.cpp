// `spax geometry CAPTURE -o height.exr [--points points.ply] [--pitch MM] [--extent MM]`:
// structured light to a height raster in millimetres, with confidence and normals.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/progress.hpp"
#include "fit/calibration/device_calibration.hpp"
#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/geometry/height_comparison.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "formats/geometry/ply.hpp"
#include "formats/material/spax_material.hpp"
#include "formats/material/spectral_exr.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kGeometryHelp =
    "usage: spax geometry CAPTURE -o HEIGHT.exr [--points POINTS.ply] [--pitch MM] [--extent MM] [--no-calibrate] [--quiet]\n\n"
    "Decodes the Gray-code frames of every camera and turntable step (on HDR frames: a shadow mask\n"
    "from white and black, each bit from a pattern and its inverse, pixels with an uncertain bit\n"
    "left out), triangulates camera against projector rays into the holder frame, removes outliers,\n"
    "and grids the points Delaunay-linearly onto a square raster centred on the turntable axis\n"
    "(--pitch, default 1 mm; --extent, default the square inside the reflectance standards).\n"
    "HEIGHT.exr has channels height (mm above the holder), confidence (1 measured, falling across\n"
    "gaps, 0 filled from the nearest cell) and normal.x/y/z, with attributes spax:pitch_mm and\n"
    "spax:origin_mm. --points writes the cloud as binary PLY (x, y, z in mm; quality = ray gap).\n"
    "When the capture names its ground truth (a simulated one), the errors against it are printed.\n"
    "CAPTURE is a folder or a manifest file; a capture with holder markers is self-calibrated first\n"
    "(as spax calibrate; --no-calibrate trusts the manifest's geometry).\n";

}  // namespace

int run_geometry(const std::vector<std::string>& argv) {
  const Args args(argv, 2, {output_option("-o", OutputKind::File), output_option("--points", OutputKind::File), {"--pitch", true}, {"--extent", true}, {"--no-calibrate", false}, {"--quiet", false}}, "spax geometry");
  if (args.help()) return std::cout << kGeometryHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax geometry: give one capture folder (spax geometry CAPTURE -o HEIGHT.exr)");
  const std::filesystem::path in = args.positional()[0], out = args.required("-o");
  GeometryOptions o;
  if (auto v = args.get("--pitch")) o.pitch_mm = parse_real(*v, "--pitch");
  if (auto v = args.get("--extent")) o.extent_mm = parse_real(*v, "--extent");
  if (!(o.pitch_mm > 0)) throw InputError("--pitch " + format_number(o.pitch_mm) + ": must be positive");
  const std::filesystem::path manifest = manifest_path(in);
  const Capture nominal = read_capture_manifest(manifest);
  const std::filesystem::path frames = frames_folder(manifest, nominal);
  auto read = [&](std::size_t i) { return read_capture_frame(frames, nominal, i); };
  Progress progress("structured light", args.flag("--quiet"));
  std::optional<DeviceCalibration> device;
  if (!nominal.markers.empty() && !args.flag("--no-calibrate")) device = calibrate_device(nominal, read);
  const Capture& capture = device ? device->capture : nominal;
  const GeometryResult g = reconstruct_geometry(capture, read, o);
  const HeightRaster& r = g.raster;

  // Both outputs are staged; the PLY is committed only once the EXR is in place.
  std::optional<AtomicOutput> ply;
  if (auto p = args.get("--points")) {
    ply.emplace(*p);
    std::vector<PlyPoint> points;
    for (const SurfacePoint& s : g.points) points.push_back({s.position.cast<float>(), s.gap_mm});
    std::ofstream file(ply->temporary(), std::ios::binary);
    const std::string bytes = ply_bytes(points, "spax geometry of " + in.string() + ", holder frame, mm");
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!file) throw InputError(*p + ": cannot write");
  }
  const std::vector<float> normals = raster_normals(r);
  ChannelImage image{r.width, r.height, {"height", "confidence", "normal.x", "normal.y", "normal.z"}, std::vector<float>(r.width * r.height * 5)};
  for (std::size_t i = 0; i < r.width * r.height; ++i) {
    image.values[5 * i] = r.height_mm[i], image.values[5 * i + 1] = r.confidence[i];
    for (int k = 0; k < 3; ++k) image.values[5 * i + 2 + static_cast<std::size_t>(k)] = normals[3 * i + static_cast<std::size_t>(k)];
  }
  image.attributes = {{"spax:pitch_mm", detail::shortest_number(r.pitch_mm)},
                      {"spax:origin_mm", detail::shortest_number(r.origin_x_mm) + " " + detail::shortest_number(r.origin_y_mm)},
                      {"spax:rows", "row 0 at the smallest y"}};
  write_channel_exr(out, image);
  if (ply) ply->commit();

  if (!args.flag("--quiet")) {
    std::size_t decoded = 0, shadowed = 0, uncertain = 0;
    for (const auto& v : g.views) decoded += v.decoded, shadowed += v.shadowed, uncertain += v.uncertain;
    std::printf("%zu views: %zu pixels decoded, %zu shadowed, %zu with an uncertain bit; %zu points (%zu outliers removed)\n", g.views.size(),
                decoded, shadowed, uncertain, g.points.size(), g.outliers);
    std::printf("height raster %zux%zu at %s mm in %s\n", r.width, r.height, format_fixed(r.pitch_mm, 3).c_str(), out.string().c_str());
    if (device)
      std::printf("device calibrated: marker RMS %.3f px (%.2f px with the manifest's geometry)\n", device->marker_rms_px, device->marker_rms_nominal_px);
    if (!capture.truth.empty() && std::filesystem::exists(manifest.parent_path() / capture.truth)) {
      const HeightComparison e = compare_heights(r, read_spax(manifest.parent_path() / capture.truth).heightfield);
      std::printf("against %s: height RMSE %s mm (median |error| %s mm), median normal error %s° over %zu cells\n", capture.truth.c_str(),
                  format_fixed(e.rmse_mm, 4).c_str(), format_fixed(e.median_abs_mm, 4).c_str(), format_fixed(e.median_normal_deg, 2).c_str(), e.cells);
    }
  }
  return 0;
}

}  // namespace spax::cli
