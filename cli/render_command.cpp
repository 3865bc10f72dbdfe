// `spax render MATERIAL ...`: one relit image, spectral or RGB, as PNG (display) or EXR (XYZ).
#include <cmath>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/display_output.hpp"
#include "cli/material_source.hpp"
#include "cli/number_arguments.hpp"
#include "cli/object_source.hpp"
#include "cli/progress.hpp"
#include "cli/spectrum_source.hpp"
#include "formats/images/image_output.hpp"
#include "formats/material/spectral_exr.hpp"
#include "render/scene/renderer.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kRenderHelp =
    "usage: spax render MATERIAL --illuminant NAME|FILE [--light dir:THETA,PHI | point:X,Y,Z] [--intensity I]\n"
    "                   [--view THETA,PHI] [--camera ortho|pinhole] [--mode spectral|rgb]\n"
    "                   [--rgb-space srgb|rec2020|acescg|sharp] [--rgb-method naive|prefiltered]\n"
    "                   [--size WxH] [--distance MM] [--filter bilinear|nearest] [--spp N] [--no-shadows] [--no-adapt]\n"
    "                   [--quiet] -o OUT.png|OUT.exr\n"
    "       spax render OBJECT ... (the same options)\n\n"
    "MATERIAL: builtin:tile [--resolution N] [--seed S], builtin:chart --spectra FILE. OBJECT: see below.\n"
    "Angles in degrees; X, Y, Z in mm in the heightfield frame (origin at a corner, z up) or the object's\n"
    "(its base on z = 0, centred on the z axis). A heightfield is seen and lit from above its horizon\n"
    "(inclinations below 90); an object from anywhere (0 to 180: from above to from below).\n"
    "Defaults: dir:45,0, view 0,0 (from above), orthographic, spectral, 512x512; for an object dir:50,-60\n"
    "and view 65,-90 (from the front, 25 degrees above the horizon). --distance: the pinhole's distance in mm\n"
    "from the centre of what is framed (default: three times its half size beyond it).\n"
    "--filter: between texel centres, the four texels' BRDFs weighted bilinearly (default) or the\n"
    "nearest texel's. --spp: rays per pixel, stratified and jittered deterministically (default 4\n"
    "for PNG, 1 for EXR); a pixel is their mean, the background blended by the share of rays that hit.\n"
    "EXR holds XYZ (Y = 1: a white diffuser facing a light of intensity 1; rays that miss count 0) and,\n"
    "with --spp above 1, A (the share of rays that hit). PNG is for display:\n"
    "the scene's white is mapped to display white (Bradford to D65, unless --no-adapt), then sRGB\n"
    "through OpenColorIO ($OCIO is honoured).\n";

const char* kDegree = "°";

}  // namespace

Light parse_light(const std::string& text, const SampledSpectrum& spd, double intensity, bool object) {
  Light light;
  light.spd = spd;
  light.intensity = intensity;
  if (text.starts_with("dir:")) {
    const auto a = parse_reals(text.substr(4), 2, "--light dir:THETA,PHI");
    if (object ? !(a[0] >= 0 && a[0] <= 180) : !(a[0] >= 0 && a[0] < 90))
      throw InputError("--light " + text + ": a directional light at " + format_number(a[0]) + kDegree +
                       (object ? " is not a direction (inclination must be in [0, 180])" : " is not above the horizon (inclination must be in [0, 90))"));
    light.direction = spherical_direction(a[0] * M_PI / 180, a[1] * M_PI / 180);
  } else if (text.starts_with("point:")) {
    const auto p = parse_reals(text.substr(6), 3, "--light point:X,Y,Z");
    light.kind = Light::Kind::Point;
    light.position = Vec3(p[0], p[1], p[2]);
  } else {
    throw InputError("--light '" + text + "': use dir:THETA,PHI or point:X,Y,Z");
  }
  return light;
}

RgbMethod parse_rgb_method(const std::string& text) {
  if (text == "naive") return RgbMethod::Naive;
  if (text == "prefiltered") return RgbMethod::Prefiltered;
  throw InputError("--rgb-method '" + text + "': use naive or prefiltered");
}

void parse_sampling(const Args& args, RenderOptions& options, unsigned default_spp) {
  const std::string filter = args.get_or("--filter", "bilinear");
  if (filter == "nearest") options.filter = TextureFilter::Nearest;
  else if (filter != "bilinear") throw InputError("--filter '" + filter + "': use bilinear or nearest");
  options.samples_per_pixel = default_spp;
  if (auto n = args.get("--spp")) {
    const std::size_t spp = parse_count(*n, "--spp");
    if (spp < 1 || spp > 256) throw InputError("--spp " + *n + ": rays per pixel must be between 1 and 256");
    options.samples_per_pixel = static_cast<unsigned>(spp);
  }
}

Camera parse_camera(const Args& args, std::size_t default_size, bool object) {
  Camera camera;
  camera.width = camera.height = default_size;
  if (object) camera.theta = 65 * M_PI / 180, camera.phi = -M_PI / 2;
  if (auto d = args.get("--distance")) {
    camera.distance_mm = parse_real(*d, "--distance");
    if (!(camera.distance_mm > 0)) throw InputError("--distance " + *d + ": the distance must be positive (mm)");
  }
  if (auto s = args.get("--size")) std::tie(camera.width, camera.height) = parse_size(*s, "--size");
  if (auto v = args.get("--view")) {
    const auto a = parse_reals(*v, 2, "--view THETA,PHI");
    camera.theta = a[0] * M_PI / 180, camera.phi = a[1] * M_PI / 180;
  }
  const std::string kind = args.get_or("--camera", "ortho");
  if (kind == "pinhole") camera.kind = Camera::Kind::Pinhole;
  else if (kind != "ortho") throw InputError("--camera '" + kind + "': use ortho or pinhole");
  return camera;
}

std::vector<OptionSpec> render_option_specs() {
  std::vector<OptionSpec> specs = {{"--illuminant", true}, {"--light", true},     {"--intensity", true}, {"--view", true},
                                   {"--camera", true},     {"--mode", true},      {"--rgb-space", true}, {"--rgb-method", true},
                                   {"--size", true},       {"--distance", true},  {"--filter", true},    {"--spp", true},       {"--no-shadows", false},
                                   {"--no-adapt", false},  {"--quiet", false},
                                   output_option("-o", OutputKind::File)};
  for (const auto& s : material_options()) specs.push_back(s);
  for (const auto& s : object_options()) specs.push_back(s);
  return specs;
}

RenderJob parse_render_job(const Args& args, unsigned default_spp, bool object) {
  RenderJob job;
  const SampledSpectrum spd = illuminant_from_argument(args.required("--illuminant"));
  const double intensity = args.get("--intensity") ? parse_real(*args.get("--intensity"), "--intensity") : 1.0;
  job.lights = {parse_light(args.get_or("--light", object ? "dir:50,-60" : "dir:45,0"), spd, intensity, object)};
  job.camera = parse_camera(args, 512, object);
  const std::string mode = args.get_or("--mode", "spectral");
  if (mode == "rgb") job.options.mode = RenderMode::Rgb;
  else if (mode != "spectral") throw InputError("--mode '" + mode + "': use spectral or rgb");
  job.options.rgb_space = &RgbSpace::by_name(args.get_or("--rgb-space", "srgb"));
  job.options.rgb_method = parse_rgb_method(args.get_or("--rgb-method", "naive"));
  job.options.shadows = !args.flag("--no-shadows");
  parse_sampling(args, job.options, default_spp);
  return job;
}

ChannelImage render_channels(const RenderResult& result, bool alpha) {
  ChannelImage image{result.width, result.height, alpha ? std::vector<std::string>{"X", "Y", "Z", "A"} : std::vector<std::string>{"X", "Y", "Z"}, {}};
  image.values.reserve(result.xyz.size() * (alpha ? 4 : 3));
  for (std::size_t i = 0; i < result.xyz.size(); ++i) {
    const Eigen::Vector3f& p = result.xyz[i];
    image.values.insert(image.values.end(), {p.x(), p.y(), p.z()});
    if (alpha) image.values.push_back(result.coverage[i]);
  }
  return image;
}

int run_render(const std::vector<std::string>& argv) {
  const Args args(argv, 2, render_option_specs(), "spax render");
  if (args.help()) return std::cout << kRenderHelp << kMaterialSourceHelp << kObjectSourceHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax render: give one MATERIAL or OBJECT (see --help)");
  const std::string out = args.required("-o");
  const std::string ext = std::filesystem::path(out).extension().string();
  if (ext != ".png" && ext != ".exr") throw InputError("spax render: -o " + out + ": the output must end in .png or .exr");

  const std::string& source = args.positional()[0];
  const LoadedSurface loaded = load_surface(source, args);
  const bool object = loaded.object.has_value();
  RenderJob job = parse_render_job(args, ext == ".png" ? 4 : 1, object);
  Progress progress("rendering", args.flag("--quiet"));
  job.options.progress = [&](double f) { progress.update(f); };
  const RenderResult result = object ? render(*loaded.object, job.camera, job.lights, job.options) : render(*loaded.material, job.camera, job.lights, job.options);
  if (ext == ".exr") {
    write_channel_exr(out, render_channels(result, job.options.samples_per_pixel > 1));
  } else {
    const DisplayTransform display;
    write_png(out, result.width, result.height, display_pixels(result, display, !args.flag("--no-adapt")));
  }
  return 0;
}

}  // namespace spax::cli
