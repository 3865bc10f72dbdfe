// `spax audit MATERIAL --illuminants A,D65,... -o DIR`: how far an RGB pipeline is off.
#include <iostream>

#include "cli/audit_report.hpp"
#include "cli/commands.hpp"
#include "cli/material_source.hpp"
#include "cli/number_arguments.hpp"
#include "cli/object_source.hpp"
#include "cli/progress.hpp"
#include "cli/spectrum_source.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {
const char* kAuditHelp =
    "usage: spax audit MATERIAL [--illuminants A,D65,F4,HP1,LED-B3] [--rgb-space srgb|rec2020|acescg|sharp]\n"
    "                  [--rgb-method naive|prefiltered] [--size WxH] [--light-theta DEG] [--filter bilinear|nearest]\n"
    "                  [--spp N] [--view THETA,PHI] [--quiet] -o DIR\n"
    "       spax audit OBJECT ... (the same options)\n\n"
    "MATERIAL: builtin:tile [--resolution N] [--seed S], builtin:chart --spectra FILE. OBJECT: see below.\n"
    "Renders the material spectrally (the reference) and as an RGB pipeline would under each\n"
    "illuminant (light at 45°, view from above), and writes DIR/audit.json, DIR/index.html and PNGs\n"
    "(renders, ΔE00 maps). Illuminants are names or spectra files (FILE or FILE#NAME). --filter and\n"
    "--spp as spax render (default bilinear, 4 rays per pixel). The statistics count the pixels wholly on\n"
    "the material whose filtered texels lie in one region (elsewhere a pixel mixes regions or background).\n"
    "An object is seen as spax render sees it (--view, default 65,-90) and lit from --light-theta (0 to 180)\n"
    "at azimuth -60; a heightfield from above, lit at azimuth 0.\n";
}

std::vector<OptionSpec> audit_option_specs() {
  std::vector<OptionSpec> specs = {{"--illuminants", true}, {"--rgb-space", true}, {"--rgb-method", true},
                                   {"--size", true},        {"--light-theta", true}, {"--filter", true}, {"--view", true}, {"--spp", true}, {"--quiet", false}, output_option("-o", OutputKind::Folder)};
  for (const auto& s : material_options()) specs.push_back(s);
  for (const auto& s : object_options()) specs.push_back(s);
  return specs;
}

AuditJob parse_audit_job(const Args& args, bool object) {
  AuditJob job;
  for (const std::string& name : split_list(args.get_or("--illuminants", "A,D65,F4,HP1,LED-B3")))
    job.illuminants.push_back(illuminant_from_argument(name));
  AuditOptions& options = job.options;
  options.rgb_space = &RgbSpace::by_name(args.get_or("--rgb-space", "srgb"));
  job.rgb_method = args.get_or("--rgb-method", "naive");
  options.rgb_method = parse_rgb_method(job.rgb_method);
  options.camera = parse_camera(args, 400, object);
  if (object) options.light_theta = 50 * M_PI / 180, options.light_phi = -M_PI / 3;
  RenderOptions sampling;
  parse_sampling(args, sampling, 4);
  options.filter = sampling.filter, options.samples_per_pixel = sampling.samples_per_pixel;
  if (auto t = args.get("--light-theta")) {
    const double deg = parse_real(*t, "--light-theta");
    if (object ? !(deg >= 0 && deg <= 180) : !(deg >= 0 && deg < 90))
      throw InputError("--light-theta " + *t + (object ? ": the inclination must be in [0, 180]" : ": the light must be above the horizon, in [0, 90)"));
    options.light_theta = deg * M_PI / 180;
  }
  return job;
}

AuditReport audit_report(const Material& material, const std::string& shown_as, bool patches, const AuditJob& job) {
  return {shown_as, job.options.rgb_space->name, job.rgb_method, patches, job.options.light_theta * 180 / M_PI, 0.0,
          audit_material(material, job.illuminants, job.options)};
}

int run_audit(const std::vector<std::string>& argv, const std::string& shown_as) {
  const Args args(argv, 2, audit_option_specs(), "spax audit");
  if (args.help()) return std::cout << kAuditHelp << kMaterialSourceHelp << kObjectSourceHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax audit: give one MATERIAL or OBJECT (see --help)");
  const std::string out = args.required("-o");
  const std::string& source = args.positional()[0];
  const LoadedSurface loaded = load_surface(source, args);
  const bool object = loaded.object.has_value();

  AuditJob job = parse_audit_job(args, object);
  Progress progress("auditing", args.flag("--quiet"));
  job.options.progress = [&](double f) { progress.update(f); };
  const std::string shown = shown_as.empty() ? source : shown_as;
  AuditReport report;
  if (object) {
    report = {shown, job.options.rgb_space->name, job.rgb_method, false, job.options.light_theta * 180 / M_PI, job.options.camera.theta * 180 / M_PI,
              audit_object(*loaded.object, job.illuminants, job.options)};
  } else {
    report = audit_report(*loaded.material, shown, source == "builtin:chart", job);
  }
  write_audit_report(out, report);
  if (!args.flag("--quiet"))
    for (const auto& a : report.illuminants)
      std::cout << a.name << ": ΔE00 mean " << a.stats.mean << ", p95 " << a.stats.p95 << ", max " << a.stats.max << "\n";
  return 0;
}

}  // namespace spax::cli
