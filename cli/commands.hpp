// The spax subcommands, one function each, called by main with the full argument list.
// Each returns the process exit code; InputError escapes to main, which prints it (exit 2).
#pragma once
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "formats/material/spectral_exr.hpp"
#include "render/scene/renderer.hpp"

namespace spax::cli {

int run_color(const std::vector<std::string>& argv);
int run_render(const std::vector<std::string>& argv);
// `shown_as` names the material in the report in place of its path (the demo audits a file in
// its temporary folder and names the final path).
int run_audit(const std::vector<std::string>& argv, const std::string& shown_as = "");
int run_material(const std::vector<std::string>& argv);
int run_info(const std::vector<std::string>& argv);
int run_convert(const std::vector<std::string>& argv);
int run_patterns(const std::vector<std::string>& argv);
int run_simulate(const std::vector<std::string>& argv);
int run_capture(const std::vector<std::string>& argv);
int run_hdr(const std::vector<std::string>& argv);
int run_geometry(const std::vector<std::string>& argv);
int run_color_calibrate(const std::vector<std::string>& argv);  // spax color calibrate
int run_scan(const std::vector<std::string>& argv);
int run_calibrate(const std::vector<std::string>& argv);
int run_demo(const std::vector<std::string>& argv);
int run_fit_images(const std::vector<std::string>& argv);
int run_lights(const std::vector<std::string>& argv);
int run_export(const std::vector<std::string>& argv);
int run_view(const std::vector<std::string>& argv);
int run_fit_brdf(const std::vector<std::string>& argv);

// Shared by render and audit.
// `object`: for a whole object (lights and views from any side, its own defaults).
Light parse_light(const std::string& text, const SampledSpectrum& spd, double intensity, bool object = false);
RgbMethod parse_rgb_method(const std::string& text);
Camera parse_camera(const Args& args, std::size_t default_size, bool object = false);
// --filter bilinear|nearest and --spp N (1..256) into options; default_spp when --spp is not given.
void parse_sampling(const Args& args, RenderOptions& options, unsigned default_spp);

// `spax render`'s options, their parsing (what the Python module's render() shares: the same
// options and messages), and the EXR's channels: X, Y, Z and, with alpha, A (the share of rays that hit).
struct RenderJob {
  std::vector<Light> lights;
  Camera camera;
  RenderOptions options;
};
std::vector<OptionSpec> render_option_specs();
RenderJob parse_render_job(const Args& args, unsigned default_spp, bool object = false);
ChannelImage render_channels(const RenderResult& result, bool alpha);

// Shared text of `spax help`.
std::string overview_help();

}  // namespace spax::cli
