#include "cli/demo/demo_object.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/demo/demo_appearance.hpp"
#include "cli/demo/demo_goals.hpp"
#include "cli/demo_page.hpp"
#include "cli/display_output.hpp"
#include "cli/number_arguments.hpp"
#include "cli/scan/scan_report.hpp"
#include "fit/geometry/cloud_comparison.hpp"
#include "fit/scan/object_comparison.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/base/json.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/images/image_output.hpp"
#include "formats/material/spax_material.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/scene/false_colour.hpp"
#include "spectral/illuminant.hpp"

namespace spax::cli {
namespace {

// A view between the dome's lowest ring (75°) and the horizon, at an azimuth between its
// cameras, lit from the side: no camera saw the object so.
constexpr double kViewTheta = 84, kViewPhi = -100, kLightTheta = 55, kLightPhi = -40;
constexpr std::size_t kSize = 384;

// The scan and the truth rendered alike (one camera framing the truth's box, one light, 4 rays
// per pixel) under D65: both images, the ΔE00 map of what a display shows, its statistics.
AppearanceStats render_against_truth(const std::filesystem::path& dir, const Object& scan, const Object& truth) {
  Camera camera;
  camera.theta = kViewTheta * M_PI / 180, camera.phi = kViewPhi * M_PI / 180, camera.width = camera.height = kSize;
  const TriangleMesh::Box box = truth.mesh->bounds();
  camera.frame = Camera::Box{box.low, box.high};
  Light light;
  light.direction = spherical_direction(kLightTheta * M_PI / 180, kLightPhi * M_PI / 180);
  light.spd = illuminant_by_name("D65");
  RenderOptions options;
  options.samples_per_pixel = 4;
  const RenderResult r_scan = render(scan, camera, {light}, options), r_truth = render(truth, camera, {light}, options);
  const DisplayTransform display;
  write_png(dir / "view_scan.png", r_scan.width, r_scan.height, display_pixels(r_scan, display));
  write_png(dir / "view_truth.png", r_truth.width, r_truth.height, display_pixels(r_truth, display));
  std::vector<float> map(r_scan.xyz.size(), 0.f);
  std::vector<bool> valid(r_scan.xyz.size(), false);
  const AppearanceStats stats = compare_lab(display_lab(r_scan), display_lab(r_truth), &map, &valid);
  const FalseColourImage image = false_colour_map(kSize, kSize, map, valid, 10.0, 2.0, "dE00");
  write_png(dir / "view_de00.png", image.width, image.height, image.rgb);
  return stats;
}

}  // namespace

void run_object_demo(const ObjectDemo& demo, ScanOptions options) {
  const std::filesystem::path& work = demo.work;
  // 1. The virtual capture: the vase in the dome, 15 cameras whose flashes are the lights, a
  //    filter wheel of 6, the projector at its 7 positions, built to tolerances.
  auto t = std::chrono::steady_clock::now();
  const bool small = demo.size == "small";
  std::vector<std::string> simulate = {"spax", "simulate", "--material", "builtin:vase", "--device", "builtin:dome", "-o", (work / "capture").string(),
                                       "--resolution", small ? "160" : "256", "--filters", "6", "--quiet"};
  if (demo.tolerance != "exact") simulate.insert(simulate.end(), {"--device-tolerance", demo.tolerance});
  run_simulate(simulate);
  const double simulate_s = seconds_since(t);

  // 2. The scan, about one (camera, light) pair in seven held out of the fit.
  t = std::chrono::steady_clock::now();
  const Capture capture = read_capture_manifest(work / "capture" / "manifest.xml");
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < capture.cameras.size(); ++k) index["c" + capture.cameras[k].id] = k;
  for (std::size_t k = 0; k < capture.lights.size(); ++k) index["l" + capture.lights[k].id] = k;
  options.fit.ward.fresnel = true;  // the vase's glazes and brass have Fresnel
  options.hold_out = [&](const CalibratedFrame& f) { return (index.at("c" + f.camera) + 3 * index.at("l" + f.light)) % 7 == 3; };
  options.scratch_folder = work;
  const ScanResult scan = scan_folder(work / "capture", options, demo.quiet);
  write_spax(work / "material.spax", scan.material);
  const double scan_s = seconds_since(t);

  // 3. The audit of the scanned object.
  t = std::chrono::steady_clock::now();
  run_audit({"spax", "audit", (work / "material.spax").string(), "--size", "384x384", "--quiet", "-o", (work / "audit").string()}, "material.spax");
  const double audit_s = seconds_since(t);

  // 4. Against the truth.
  const Object truth = builtin_object("vase", {});
  const ObjectGeometry& shape = *scan.object;
  const CloudComparison geometry = compare_mesh(shape.mesh->mesh, &shape.mesh->unseen, *truth.mesh, capture);
  const ObjectRecovery recovery = compare_object(scan.material, truth);
  const HeldOutError held = held_out_error(scan, options.fit.ward);
  const AppearanceStats view = render_against_truth(work, object_of(scan.material), truth);
  const ObjectRecovery::Part* rim = nullptr;
  for (const ObjectRecovery::Part& p : recovery.regions)
    if (p.name == "rim") rim = &p;
  const double held_ratio = held.noise_rel_rmse > 0 ? held.rel_rmse / held.noise_rel_rmse : 0;
  const double held_median_ratio = held.noise_rel_median > 0 ? held.rel_median / held.noise_rel_median : 0;
  const std::vector<DemoGoal> goals = {
      {"normal_deg_median", "median normal error, deg", recovery.all.normal_deg_median, 1.0},
      {"alpha_rel_median", "median relative error of alpha_x, alpha_y (texels that kept a lobe)", recovery.all.alpha_rel_median, 0.05},
      {"lobe_missing_fraction", "share of the truth's lobed texels the scan gave no lobe", recovery.all.lobe_missing_fraction, 0},
      {"phi_deg_median_rim", "median anisotropy-axis error on the brushed rim, deg", rim ? rim->phi_deg_median : NAN, 3.0},
      {"kd_dE00_mean", "mean kd CIEDE2000 under D65", recovery.all.kd_de00_mean, 1.0},
      {"held_out_over_noise", "held-out relative RMSE over the measurements' own noise", held_ratio, 1.1},
      {"held_out_median_over_noise", "the same of the medians (|error| and sigma over measured + 0.01)", held_median_ratio, 1.1},
      {"view_de00_mean", "mean display CIEDE2000, scan against truth, from an unseen view (D65)", view.delta_e.mean, 0},
      {"mesh_accuracy_mm", "mesh to truth, mean distance, mm", geometry.accuracy.mean, 0},
      {"mesh_accuracy_aligned_mm", "the same once the best similarity is taken out, mm", geometry.accuracy_aligned.mean, 0},
      {"mesh_completeness", "share of the measurable truth within 0.2 mm of the mesh", geometry.completeness.within, 0},
  };

  Json j;
  j.begin_object().key("object").value("builtin:vase").key("device").value("builtin:dome").key("size").value(demo.size).key("tolerance").value(demo.tolerance);
  j.key("recovery").begin_object();
  for (const DemoGoal& g : goals) j.key(g.key).value(g.value);
  j.key("texels").value(static_cast<double>(recovery.all.texels)).key("far_texels").value(static_cast<double>(recovery.far_texels));
  j.key("regions").begin_array();
  for (const ObjectRecovery::Part& p : recovery.regions)
    j.begin_object().key("region").value(p.name).key("texels").value(static_cast<double>(p.texels)).key("normal_deg_median").value(p.normal_deg_median)
        .key("alpha_rel_median").value(p.alpha_rel_median).key("lobe_missing_fraction").value(p.lobe_missing_fraction).key("phi_deg_median").value(p.phi_deg_median)
        .key("kd_dE00_median").value(p.kd_de00_median).key("kd_dE00_mean").value(p.kd_de00_mean).end_object();
  j.end_array().end_object();
  j.key("held_out").begin_object().key("samples").value(static_cast<double>(held.samples)).key("rel_rmse").value(held.rel_rmse).key("noise_rel_rmse").value(held.noise_rel_rmse)
      .key("rel_median").value(held.rel_median).key("noise_rel_median").value(held.noise_rel_median).end_object();
  j.key("geometry").begin_object().key("accuracy_mean_mm").value(geometry.accuracy.mean).key("accuracy_aligned_mean_mm").value(geometry.accuracy_aligned.mean);
  j.key("completeness_within").value(geometry.completeness.within).key("median_normal_deg").value(geometry.median_normal_deg).end_object();
  j.key("view").begin_object().key("theta_deg").value(kViewTheta).key("phi_deg").value(kViewPhi).key("de00_mean").value(view.delta_e.mean).key("de00_p95").value(view.delta_e.p95)
      .key("de00_over_5_fraction").value(view.over_5_fraction).key("pixels").value(static_cast<double>(view.delta_e.pixels)).end_object();
  finish_demo_report(j, work, simulate_s, scan_s, audit_s, scan);

  std::ostringstream html;
  html << demo_page_head("spax demo --object", ".ok{color:#070}.miss{color:#a00}img{margin:4px}");
  html << "<h1>spax demo: builtin:vase in the virtual dome</h1>\n<p>" << capture.frames.size() << " frames from " << capture.cameras.size() << " cameras ("
       << html_escape(demo.tolerance == "exact" ? "the exact device" : "a device built to --device-tolerance " + demo.tolerance) << "); " << scan.samples << " samples on "
       << scan.surface_texels << " atlas texels of " << format_fixed(scan.geometry.raster.pitch_mm, 2) << " mm on the surface; " << held.samples
       << " samples of held-out (camera, light) pairs.</p>\n<p>Recovery over the " << recovery.all.texels << " fitted texels, each against the true vase at its closest point:</p>\n"
       << "<table><tr><th>recovery</th><th>value</th><th>goal</th></tr>\n";
  html << goals_html(goals);
  html << "</table>\n<h2>Per region</h2>\n<table><tr><th>region</th><th>texels</th><th>normal, deg</th><th>α rel. error</th><th>no lobe</th><th>axis, deg</th><th>kd ΔE00 median</th></tr>\n";
  for (const ObjectRecovery::Part& p : recovery.regions)
    html << "<tr><td>" << html_escape(p.name) << "</td><td>" << p.texels << "</td><td>" << format_fixed(p.normal_deg_median, 2) << "</td><td>" << format_fixed(p.alpha_rel_median, 3)
         << "</td><td>" << format_fixed(100 * p.lobe_missing_fraction, 0) << " %</td><td>" << (p.anisotropic_texels ? format_fixed(p.phi_deg_median, 2) : std::string("—")) << "</td><td>"
         << format_fixed(p.kd_de00_median, 2) << "</td></tr>\n";
  html << "</table>\n<h2>From a view no camera had</h2>\n<p>θ " << kViewTheta << "°, φ " << kViewPhi << "°, lit from θ " << kLightTheta << "°, D65: the scan, the truth, and "
       << "CIEDE2000 between what a display shows of them (mean " << format_fixed(view.delta_e.mean, 2) << ", 95th percentile " << format_fixed(view.delta_e.p95, 2) << ").</p>\n"
       << "<img src=\"view_scan.png\" alt=\"the scan\"><img src=\"view_truth.png\" alt=\"the truth\"><img src=\"view_de00.png\" alt=\"ΔE00 map\">\n"
       << "<p>Timing: simulate " << format_fixed(simulate_s, 1) << " s, scan " << format_fixed(scan_s, 1) << " s, audit " << format_fixed(audit_s, 1)
       << " s. The audit: <a href=\"audit/index.html\">audit/index.html</a>; the object: material.spax; the capture: capture/.</p>\n</body></html>\n";
  write_file_atomically(work / "index.html", html.str());

  if (demo.quiet) return;
  std::printf("spax demo --object (%s): simulate %.1f s, scan %.1f s, audit %.1f s\n", demo.size.c_str(), simulate_s, scan_s, audit_s);
  print_goals(goals, 72);
}

}  // namespace spax::cli
