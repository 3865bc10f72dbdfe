// `spax demo [-o DIR] [--size small|medium]`: builtin:tile → spax simulate → spax scan → spax
// audit → the scan compared with the truth, in DIR/report.json and DIR/index.html.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/demo/demo_appearance.hpp"
#include "cli/demo/demo_goals.hpp"
#include "cli/demo/demo_btf.hpp"
#include "cli/demo/demo_object.hpp"
#include "cli/demo_page.hpp"
#include "cli/number_arguments.hpp"
#include "cli/scan/scan_report.hpp"
#include "fit/scan/svbrdf_comparison.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/base/json.hpp"
#include "formats/material/spax_material.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kDemoHelp =
    "usage: spax demo [-o DIR] [--size small|medium] [--model ward-gm|ward-duer|ward|btf] [--lobes auto|per-band] [--btf-components K]\n"
    "                 [--btf-sampling dome1|RINGS] [--device-tolerance MM,DEG[,FRACTION]|exact] [--object] [--threads N] [--quiet]\n\n"
    "--lobes is spax scan's (the lobe's colour by evidence, or per band everywhere).\n"
    "The main job on built-in data: builtin:tile (a glazed relief tile with a brushed-metal band)\n"
    "captured by the virtual builtin:tac7 with sensor noise (small: 272² cameras, 2 turntable steps,\n"
    "exposures of 0.25, 1 and 4 ms, 30 white LEDs, 4 LEDs behind 10 filters; medium: 448², 3 steps), scanned with every\n"
    "sixth white LED held out, audited, and compared with the truth: median normal, roughness and\n"
    "anisotropy-axis errors, kd ΔE00 under D65, height RMSE, and the held-out samples' relative\n"
    "RMSE; and by what a person sees: renders of the scan against renders of the truth resampled to the\n"
    "scan's texel pitch (and at its own), ΔE00 on display sRGB under D65 and A. Writes DIR (default\n"
    "spax-demo; must not exist) with capture/, material.spax, audit/, report.json and index.html, and\n"
    "prints the table. The device is built to tolerances, as a real one is (--device-tolerance,\n"
    "default 2,1: cameras and projector moved by up to 2 mm and turned by up to 1°, focal lengths\n"
    "and principal points off by up to 1 %, the turntable's axis tilted; see spax simulate), with\n"
    "ArUco markers on its holder, so the scan self-calibrates it first; exact renders with the\n"
    "manifest's geometry and no markers.\n\n"
    "--model btf scans it with the BTF backend instead (--btf-components, --btf-sampling as spax scan) and\n"
    "reports the held-out error with and without hole filling, with all samples and 30 % removed, per\n"
    "region and against the sampling floor, and the error against component count (about 9 minutes).\n\n"
    "--object runs a whole object instead: builtin:vase in the virtual builtin:dome (15 cameras whose flashes are\n"
    "the lights, 6 filters, the projector at 7 positions; small: 160² cameras, medium: 256²), built to\n"
    "--device-tolerance (no markers in view: the scan adjusts the device to its own structured light), with about\n"
    "one (camera, light) pair in seven held out; scanned (the mesh, its atlas, the Ward fit on its texels),\n"
    "audited, and compared with the true vase texel by texel (median normal error, alpha where a lobe was kept,\n"
    "the rim's anisotropy axis, kd ΔE00), the held-out samples' error beside their own noise, the mesh's\n"
    "accuracy, and renders of scan and truth from a view no camera had with their ΔE00 map.\n";

}  // namespace

int run_demo(const std::vector<std::string>& argv) {
  const Args args(argv, 2, {output_option("-o", OutputKind::NewFolder), {"--size", true}, {"--model", true}, {"--lobes", true}, {"--btf-components", true}, {"--btf-sampling", true}, {"--device-tolerance", true}, {"--threads", true}, {"--object", false}, {"--quiet", false}}, "spax demo");
  if (args.help()) return std::cout << kDemoHelp, 0;
  const std::filesystem::path out = args.get_or("-o", "spax-demo");
  if (!args.get("-o")) check_output(out, OutputKind::NewFolder);  // Args checked a given -o
  const std::string size = args.get_or("--size", "small");
  if (size != "small" && size != "medium") throw InputError("--size '" + size + "': use small or medium");
  ScanOptions options;
  parse_model(args, options);
  if (options.dichromatic) throw InputError("--model blinn-phong: the demo compares Ward fits with the tile's Ward truth; use spax scan for blinn-phong");
  apply_threads(args);
  const bool quiet = args.flag("--quiet");
  AtomicFolder folder(out);  // nothing appears at DIR unless every step succeeds
  const std::filesystem::path work = folder.path();

  if (args.flag("--object")) {
    if (options.btf) throw InputError("--object: the object demo fits the Ward model (not --model btf yet)");
    run_object_demo({work, size, args.get_or("--device-tolerance", "2,1"), quiet}, options);
    folder.commit();
    if (!quiet) std::printf("%s: report.json, index.html, material.spax, audit/, capture/\n", out.string().c_str());
    return 0;
  }

  // 1. The virtual capture, through the same command a user runs.
  auto t = std::chrono::steady_clock::now();
  const bool small = size == "small";
  std::vector<std::string> simulate = {"spax", "simulate", "--material", "builtin:tile", "--device", "builtin:tac7", "-o", (work / "capture").string(), "--resolution",
                small ? "272" : "448", "--turntable-steps", small ? "2" : "3", "--exposures", "3", "--shortest-exposure", "0.00025", "--material-resolution", small ? "256" : "512",
                "--quiet"};
  const std::string tolerance = args.get_or("--device-tolerance", "2,1");
  if (tolerance != "exact") simulate.insert(simulate.end(), {"--device-tolerance", tolerance});
  run_simulate(simulate);
  const double simulate_s = seconds_since(t);

  // 2. The scan, every sixth white LED held out of the fit.
  t = std::chrono::steady_clock::now();
  const Capture capture = read_capture_manifest(work / "capture" / "manifest.xml");
  std::set<std::string> held_out;
  std::size_t white = 0;
  for (const CaptureLight& l : capture.lights)
    if (l.kind == "white" && white++ % 6 == 3) held_out.insert(l.id);
  if (options.btf) {
    run_btf_demo({work, capture, held_out, size, simulate_s, quiet}, options);
    folder.commit();
    std::printf("%s: report.json, index.html, material.spax, capture/\n", out.string().c_str());
    return 0;
  }
  options.fit.ward.fresnel = true;  // the tile's glaze and metal have Fresnel
  options.hold_out = [&](const CalibratedFrame& f) { return held_out.count(f.light) > 0; };
  options.scratch_folder = work;  // as spax scan: the calibrated frames wait on disk
  const ScanResult scan = scan_folder(work / "capture", options, quiet);
  write_spax(work / "material.spax", scan.material);
  const double scan_s = seconds_since(t);

  // 3. The audit of the scanned material.
  t = std::chrono::steady_clock::now();
  run_audit({"spax", "audit", (work / "material.spax").string(), "--size", "384x384", "--quiet", "-o", (work / "audit").string()},
            (out / "material.spax").string());
  const double audit_s = seconds_since(t);

  // 4. Against the truth: the parameters, held-out samples, and renders as a person sees them.
  const Material truth = read_spax(work / "capture" / "truth.spax");
  const std::vector<AppearanceComparison> appearance = compare_appearance(work, scan.material, scan.geometry.raster, truth);
  const SvbrdfComparison comparison = compare_svbrdf(scan, truth, scan.device ? scan.device->capture : capture);
  const SvbrdfRecovery& rec = comparison.smooth;
  const SpecularColourRecovery specular = compare_specular_colour(scan, truth);
  double worst_ks_de = 0;  // over the regions whose truth has a lobe
  for (const SpecularColourRecovery::Region& region : specular.regions)
    if (region.truth_has_lobe && std::isfinite(region.ks_dE00_mean)) worst_ks_de = std::max(worst_ks_de, region.ks_dE00_mean);
  const std::vector<DemoGoal> goals = {
      {"normal_deg_median", "median normal error, deg", rec.normal_deg_median, 1.0},
      {"alpha_rel_median", "median relative error of alpha_x, alpha_y", rec.alpha_rel_median, 0.05},
      {"phi_deg_median", "median anisotropy-axis error, deg (alpha_y/alpha_x > 1.5)", rec.phi_deg_median, 3.0},
      {"kd_dE00_mean", "mean kd CIEDE2000 under D65", rec.kd_dE00_mean, 1.0},
      {"height_rmse_mm", "height RMSE, mm", rec.height_rmse_mm, 0},
      {"rerender_rel_rmse", "relative RMSE of held-out samples", rec.rerender_rel_rmse, 0.03},
      {"rerender_rel_median", "median relative error of held-out samples", rec.rerender_rel_median, 0},
      {"measured_rel_rmse", "relative RMSE of the held-out measurements themselves", rec.measured_rel_rmse, 0},
      {"ks_cv_over_half_fraction", "share of lobes whose ks varies over the spectrum by CV > 0.5", specular.ks_cv_over_half_fraction, 0.05},
      {"lobe_on_lobe_free_fraction", "share of lobe-free truth texels the scan gave a lobe", specular.lobe_on_lobe_free_fraction, 0.05},
      {"ks_dE00_worst_region", "worst region's mean ks CIEDE2000 (D65, at the truth's Y)", worst_ks_de, 2.0},
      {"border_filled_fraction", "share of the raster's border texels whose fit failed", specular.border_filled_fraction, 0.05},
  };

  Json j;
  j.begin_object().key("size").value(size).key("recovery").begin_object();
  for (const DemoGoal& g : goals) j.key(g.key).value(g.value);
  j.key("texels").value(static_cast<double>(rec.texels)).key("specular_texels").value(static_cast<double>(rec.specular_texels));
  j.key("anisotropic_texels").value(static_cast<double>(rec.anisotropic_texels)).key("held_out_samples").value(static_cast<double>(rec.held_out_samples));
  j.key("smooth_deg").value(comparison.smooth_deg);
  j.key("rerender_rel_rmse_by_region").begin_object();
  for (const SvbrdfRecovery::Region& region : rec.regions) j.key(region.name).value(region.rerender_rel_rmse);
  j.end_object();
  j.end_object();
  // The same over every compared texel, grooves and ridges narrower than a texel included.
  const SvbrdfRecovery& all = comparison.all;
  j.key("recovery_all_texels").begin_object();
  j.key("normal_deg_median").value(all.normal_deg_median).key("alpha_rel_median").value(all.alpha_rel_median).key("phi_deg_median").value(all.phi_deg_median);
  j.key("kd_dE00_mean").value(all.kd_dE00_mean).key("rerender_rel_rmse").value(all.rerender_rel_rmse).key("rerender_rel_median").value(all.rerender_rel_median);
  j.key("measured_rel_rmse").value(all.measured_rel_rmse).key("texels").value(static_cast<double>(all.texels));
  j.end_object();
  j.key("specular_colour").begin_object().key("lobe_texels").value(static_cast<double>(specular.lobe_texels));
  j.key("ks_cv_over_half_fraction").value(specular.ks_cv_over_half_fraction).key("lobe_free_truth_texels").value(static_cast<double>(specular.lobe_free_truth_texels));
  j.key("lobe_on_lobe_free_fraction").value(specular.lobe_on_lobe_free_fraction).key("border_filled_fraction").value(specular.border_filled_fraction);
  j.key("inside_filled_fraction").value(specular.inside_filled_fraction).key("regions").begin_array();
  for (const SpecularColourRecovery::Region& region : specular.regions)
    j.begin_object().key("region").value(region.name).key("texels").value(static_cast<double>(region.texels)).key("truth_has_lobe").value(region.truth_has_lobe)
        .key("lobe_fraction").value(region.lobe_fraction).key("ks_cv_median").value(region.ks_cv_median).key("ks_dE00_mean").value(region.ks_dE00_mean).end_object();
  j.end_array().end_object();
  appearance_json(j, appearance);
  finish_demo_report(j, work, simulate_s, scan_s, audit_s, scan);

  std::ostringstream html;
  html << demo_page_head("spax demo", ".ok{color:#070}.miss{color:#a00}");
  html << "<h1>spax demo: builtin:tile through the virtual tac7</h1>\n<p>" << html_escape(size) << " capture: " << capture.frames.size()
       << " frames; " << scan.samples << " samples on " << scan.geometry.raster.width << "×" << scan.geometry.raster.height
       << " texels; " << held_out.size() << " white LEDs held out of the fit.</p>\n<p>Recovery over the " << rec.texels << " texels where the tile is smooth at the texel's scale (its normal turns by less than "
       << comparison.smooth_deg << "° across a texel; " << comparison.all.texels << " texels compared in all, see report.json's recovery_all_texels):</p>\n"
       << "<table><tr><th>recovery</th><th>value</th><th>goal</th></tr>\n";
  html << goals_html(goals);
  html << "</table>\n<p>Timing: simulate " << format_fixed(simulate_s, 1) << " s, scan " << format_fixed(scan_s, 1) << " s, audit "
       << format_fixed(audit_s, 1) << " s.</p>\n<p>The scanned material's audit (spectral against RGB relighting): <a href=\"audit/index.html\">audit/index.html</a>. "
       << "The material: material.spax (spax info material.spax); the capture: capture/.</p>\n";
  html << "<h2>The highlights' colour</h2>\n<p>Per region of the truth: the share of its scanned texels with a lobe (mean ks over the spectrum above 0.01), "
          "the median coefficient of variation of their ks over the spectrum (0: a neutral highlight, the light's colour), and where both have a lobe the mean "
          "CIEDE2000 of ks as a colour under D65, the scan's scaled to the truth's luminance (its colour, not its strength, which trades against F0). "
          "Lobes on lobe-free truth texels: " << format_fixed(100 * specular.lobe_on_lobe_free_fraction, 1) << " %; lobes with CV above 0.5: "
       << format_fixed(100 * specular.ks_cv_over_half_fraction, 1) << " % of " << specular.lobe_texels << "; failed fits on the border: "
       << format_fixed(100 * specular.border_filled_fraction, 1) << " % (inside " << format_fixed(100 * specular.inside_filled_fraction, 1) << " %).</p>\n"
       << "<table><tr><th>region</th><th>truth</th><th>texels with a lobe</th><th>ks CV median</th><th>ks ΔE00 mean</th></tr>\n";
  for (const SpecularColourRecovery::Region& region : specular.regions)
    html << "<tr><td>" << html_escape(region.name) << "</td><td>" << (region.truth_has_lobe ? "lobe" : "matte") << "</td><td>" << format_fixed(100 * region.lobe_fraction, 1)
         << " %</td><td>" << format_fixed(region.ks_cv_median, 3) << "</td><td>" << (std::isfinite(region.ks_dE00_mean) ? format_fixed(region.ks_dE00_mean, 2) : std::string("—")) << "</td></tr>\n";
  html << "</table>\n";
  html << appearance_html(appearance, scan.geometry.raster.pitch_mm, truth.heightfield.pitch());
  html << "</body></html>\n";
  write_file_atomically(work / "index.html", html.str());
  folder.commit();

  std::printf("spax demo (%s): simulate %.1f s, scan %.1f s, audit %.1f s\n", size.c_str(), simulate_s, scan_s, audit_s);
  std::printf("over the %zu texels where the tile is smooth at 1 mm (normal turns < %g° across a texel; %zu compared in all):\n", rec.texels,
              comparison.smooth_deg, all.texels);
  print_goals(goals, 58);
  for (const AppearanceComparison& a : appearance)
    std::printf("  renders under %s against the truth at the scan's pitch, ΔE00 mean, p95, share > 5: %.2f, %.2f, %.1f %% (a perfect scan at this pitch: %.2f, %.2f, %.1f %%);\n"
                "    inside regions %.2f, %.2f, %.1f %% (perfect: %.2f, %.2f, %.1f %%); against the full-resolution truth %.2f, %.2f, %.1f %%\n",
                a.illuminant.c_str(), a.resampled.delta_e.mean, a.resampled.delta_e.p95, 100 * a.resampled.over_5_fraction, a.floor.delta_e.mean, a.floor.delta_e.p95,
                100 * a.floor.over_5_fraction, a.inside_regions.delta_e.mean, a.inside_regions.delta_e.p95, 100 * a.inside_regions.over_5_fraction,
                a.floor_inside_regions.delta_e.mean, a.floor_inside_regions.delta_e.p95, 100 * a.floor_inside_regions.over_5_fraction, a.full_resolution.delta_e.mean,
                a.full_resolution.delta_e.p95, 100 * a.full_resolution.over_5_fraction);
  std::printf("  the highlights' colour per region (lobe share, ks CV median, ks ΔE00 mean):");
  for (const SpecularColourRecovery::Region& region : specular.regions)
    std::printf(" %s %.0f %%, %.2f, %s;", region.name.c_str(), 100 * region.lobe_fraction, region.ks_cv_median,
                std::isfinite(region.ks_dE00_mean) ? format_fixed(region.ks_dE00_mean, 2).c_str() : "-");
  std::printf("\n%s: report.json, index.html, material.spax, audit/, capture/\n", out.string().c_str());
  return 0;
}

}  // namespace spax::cli
