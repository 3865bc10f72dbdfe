#include "cli/scan/scan_report.hpp"

#include <algorithm>
#include <cstdio>

#include "cli/scan/calibration_report.hpp"
#include "cli/number_arguments.hpp"
#include "spectral/median.hpp"

namespace spax::cli {
namespace {

struct FitCounts {
  std::size_t fitted = 0, filled = 0, unseen = 0;
  std::size_t lobe[3] = {0, 0, 0};  // texels fitted or filled, by LobeColour
  double median_residual = 0, median_iterations = 0;
};

FitCounts count_fit(const SvbrdfFitResult& fit) {
  FitCounts c;
  std::vector<double> residual, iterations;
  for (std::size_t t = 0; t < fit.flag.size(); ++t) {
    if (fit.flag[t] == kTexelFitted) ++c.fitted, residual.push_back(fit.rel_rms[t]), iterations.push_back(fit.iterations[t]);
    else if (fit.flag[t] == kTexelFilled) ++c.filled;
    else ++c.unseen;
    if ((fit.flag[t] == kTexelFitted || fit.flag[t] == kTexelFilled) && t < fit.lobe.size() && fit.lobe[t] < 3) ++c.lobe[fit.lobe[t]];
  }
  c.median_residual = median(residual, 0.0), c.median_iterations = median(iterations, 0.0);
  return c;
}

const char* lobe_name(LobeColour lobe) {
  return lobe == LobeColour::none ? "none" : lobe == LobeColour::neutral ? "neutral" : "coloured";
}

// A whole object's shape and atlas, and how far the device moved to explain its light.
void object_report_json(Json& j, const ScanResult& scan, const FitCounts& c) {
  const ObjectGeometry& o = *scan.object;
  j.key("object").begin_object();
  j.key("mesh").begin_object().key("vertices").value(static_cast<double>(o.mesh->mesh.positions.size())).key("faces").value(static_cast<double>(o.mesh->mesh.faces.size()));
  j.key("area_mm2").value(o.mesh->mesh.surface_area()).key("closed").value(o.mesh->closed).key("seconds").value(o.mesh_seconds).end_object();
  const TextureAtlas& a = *o.atlas;
  j.key("atlas").begin_object().key("width").value(static_cast<double>(a.width)).key("height").value(static_cast<double>(a.height)).key("pitch_mm").value(a.pitch_mm);
  j.key("charts").value(static_cast<double>(a.charts)).key("utilisation").value(a.utilisation).key("l2_stretch").value(a.l2_stretch);
  j.key("seconds").value(o.atlas_seconds).end_object();
  // Texels off the surface (gutters, unused space) have no samples and count as unseen.
  const std::size_t off_surface = a.width * std::size_t{a.height} - scan.surface_texels;
  j.key("surface_texels").value(static_cast<double>(scan.surface_texels)).key("unseen_surface_texels").value(static_cast<double>(c.unseen - std::min(c.unseen, off_surface)));
  if (o.adjusted)
    j.key("device_adjustment").begin_object().key("rms_px").value(o.adjusted->rms_px).key("rms_nominal_px").value(o.adjusted->rms_nominal_px)
        .key("kept_nominal").value(o.adjusted->kept_nominal).key("points").value(static_cast<double>(o.adjusted->points)).end_object();
  if (o.turntable)
    j.key("turntable_alignment").begin_object().key("misfit_mm").value(o.turntable->misfit_mm).key("misfit_nominal_mm").value(o.turntable->misfit_nominal_mm)
        .key("kept_nominal").value(o.turntable->kept_nominal).end_object();
  j.end_object();
}

}  // namespace

Json scan_report_json(const ScanResult& scan) {
  const FitCounts c = count_fit(scan.fit);
  const HeightRaster& r = scan.geometry.raster;
  Json j;
  j.begin_object();
  j.key("texels").value(static_cast<double>(r.width * r.height)).key("width").value(static_cast<double>(r.width));
  j.key("height").value(static_cast<double>(r.height)).key("pitch_mm").value(r.pitch_mm);
  j.key("bands").begin_array();
  for (const SampleBand& b : scan.bands) j.value(b.filter.empty() ? b.light_kind : b.filter);
  j.end_array();
  j.key("frames").value(static_cast<double>(scan.frames)).key("samples").value(static_cast<double>(scan.samples));
  // What the memory follows: the largest tile's samples, and the frames waiting on disk instead.
  j.key("tiles").value(static_cast<double>(scan.tiles)).key("largest_tile_samples").value(static_cast<double>(scan.largest_tile_samples));
  j.key("spilled_frame_bytes").value(static_cast<double>(scan.spilled_bytes));
  if (scan.device) {  // what the self-calibration changed (spax calibrate --report has the rest)
    j.key("device_calibration");
    calibration_report_json(j, *scan.device, scan.device->capture, std::nullopt);
  }
  j.key("fit").begin_object();
  j.key("model").value(scan.material.metadata.count("model") ? scan.material.metadata.at("model") : std::string());
  j.key("fitted").value(static_cast<double>(c.fitted)).key("filled").value(static_cast<double>(c.filled)).key("unseen").value(static_cast<double>(c.unseen));
  j.key("median_rel_residual").value(c.median_residual).key("median_iterations").value(c.median_iterations);
  // The lobe each texel's samples support (BIC): Lambert alone, a neutral lobe, a coloured one.
  j.key("lobes").begin_object().key("none").value(static_cast<double>(c.lobe[0])).key("neutral").value(static_cast<double>(c.lobe[1]));
  j.key("coloured").value(static_cast<double>(c.lobe[2])).end_object();
  j.key("seeds").begin_array();
  for (const ClusterSeed& s : scan.fit.seeds)
    j.begin_object().key("cluster").value(static_cast<double>(s.cluster)).key("alpha_x").value(s.shape.alpha_x).key("alpha_y").value(s.shape.alpha_y).key("phi").value(s.phi).key("f0").value(s.shape.f0)
        .key("anisotropic").value(s.anisotropic).key("lobe").value(lobe_name(s.lobe)).key("median_rel_residual").value(s.rel_rms)
        .key("alpha_spread").value(s.alpha_spread).key("ks_spread").value(s.ks_spread).key("f0_spread").value(s.f0_spread).end_object();
  j.end_array().end_object();
  if (!scan.btf.compression.btf.channels.empty()) {
    const DfmfCompression& d = scan.btf.compression;
    j.key("btf").begin_object().key("directions").value(static_cast<double>(d.btf.views.size()));
    j.key("channels").begin_array();
    for (const std::string& n : d.btf.channel_names) j.value(n);
    j.end_array().key("components").begin_array();
    for (const DfmfChannel& c : d.btf.channels) j.value(static_cast<double>(c.S.size()));
    j.end_array().key("channel_error").begin_array();
    for (double e : d.channel_error) j.value(e);
    j.end_array().key("error_by_components").begin_array();
    for (const std::vector<double>& errors : d.error_by_components) {
      j.begin_array();
      for (double e : errors) j.value(e);
      j.end_array();
    }
    j.end_array().key("passes").value(static_cast<double>(d.passes)).key("mean_confidence").value(scan.btf.mean_confidence);
    j.key("fill_training_error").value(scan.btf.fill_training_error).key("texel_direction_pairs").value(static_cast<double>(scan.btf.texel_directions));
    j.key("resample_seconds").value(scan.btf.resample_seconds).end_object();
  }
  if (scan.object) object_report_json(j, scan, c);
  std::size_t points = scan.geometry.point_count;
  j.key("geometry").begin_object().key("points").value(static_cast<double>(points)).key("outliers").value(static_cast<double>(scan.geometry.outliers)).end_object();
  j.key("seconds").begin_object();
  for (const auto& [stage, s] : scan.seconds) j.key(stage).value(s);
  j.end_object();
  // Parts of two stages, for the model of what a cluster shares (docs/cluster.md).
  j.key("stage_parts").begin_object().key("geometry_views").value(scan.geometry.views_seconds).key("geometry_cloud").value(scan.geometry.cloud_seconds);
  for (int p = 0; p < 3; ++p) j.key("fit_pass" + std::to_string(p + 1)).value(scan.fit.pass_seconds[static_cast<std::size_t>(p)]);
  j.end_object();
  j.end_object();
  return j;
}

void print_scan_summary(const ScanResult& scan, const std::filesystem::path& out) {
  const FitCounts c = count_fit(scan.fit);
  const HeightRaster& r = scan.geometry.raster;
  double total = 0;
  for (const auto& [stage, s] : scan.seconds) total += s;
  std::printf("%s: %zux%zu texels at %s mm, %zu bands, %zu samples from %zu lit frames\n", out.string().c_str(), r.width, r.height,
              format_fixed(r.pitch_mm, 3).c_str(), scan.bands.size(), scan.samples, scan.frames);
  if (scan.object) {
    const ObjectGeometry& o = *scan.object;
    if (o.adjusted)
      std::printf("device adjusted to its structured light: %.3f px RMS (%.3f px as the manifest says)%s\n", o.adjusted->rms_px, o.adjusted->rms_nominal_px,
                  o.adjusted->kept_nominal ? "; the manifest's device kept" : "");
    std::printf("object: %zu points; mesh %zu faces (%s), %s mm²; atlas %u x %u texels of %s mm, %u charts, %zu texels on the surface\n", o.cloud.points.size(),
                o.mesh->mesh.faces.size(), o.mesh->closed ? "closed" : "not closed", format_fixed(o.mesh->mesh.surface_area(), 0).c_str(), o.atlas->width,
                o.atlas->height, format_number(o.atlas->pitch_mm).c_str(), o.atlas->charts, scan.surface_texels);
  }
  if (scan.device) {
    const DeviceCalibration& d = *scan.device;
    std::printf("device calibrated from %zu marker corners and %zu Gray-code pairs (RMS %.3f px; %.2f px with the manifest's geometry): cameras moved up to %.2f mm and %.3f°, the projector %.2f mm and %.3f°\n",
                d.marker_corners, d.correspondences, d.marker_rms_px, d.marker_rms_nominal_px, d.change.camera_position_mm_max(), d.change.camera_rotation_deg_max(),
                d.change.projector.position_mm, d.change.projector.rotation_deg);
  }
  if (!scan.btf.compression.btf.channels.empty())
    std::printf("btf: %zu × %zu direction pairs, %zu channels, up to %zu components, luminance error %s; %zu texels seen, %zu unseen; %s s\n",
                scan.btf.compression.btf.views.size(), scan.btf.compression.btf.lights.size(), scan.btf.compression.btf.channels.size(),
                static_cast<std::size_t>(scan.btf.compression.btf.channels.front().S.size()), format_fixed(scan.btf.compression.channel_error.front(), 4).c_str(),
                c.fitted, c.unseen, format_fixed(total, 1).c_str());
  else if (scan.fit.seeds.empty())  // the dichromatic backend: closed-form per texel, no residual map
    std::printf("fit (dichromatic): %zu texels fitted, %zu unseen; %s s\n", c.fitted, c.unseen, format_fixed(total, 1).c_str());
  else
    std::printf("fit: %zu texels fitted, %zu filled from their cluster, %zu unseen; median relative residual %s, median %g iterations; %s s\n",
                c.fitted, c.filled, c.unseen, format_fixed(c.median_residual, 4).c_str(), c.median_iterations, format_fixed(total, 1).c_str());
}

}  // namespace spax::cli
