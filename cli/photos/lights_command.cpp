// `spax lights --sphere LIST.txt [--mask SPHERE_MASK.png] [--camera ortho|pinhole:F_PX[,CX,CY]]
// [--white MASK.png --intensities-out RGB.txt] -o DIRS.txt`: light directions from a mirror
// sphere in each light's image (and intensities from a white target), in fit-images' convention.
#include <cmath>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/photos/light_images.hpp"
#include "cli/number_arguments.hpp"
#include "fit/light_dome/light_calibration.hpp"
#include "fit/light_dome/sphere_silhouette.hpp"
#include "formats/base/atomic_file.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kLightsHelp =
    "usage: spax lights --sphere LIST.txt [--mask SPHERE_MASK.png] [--camera ortho|pinhole:F_PX[,CX,CY]]\n"
    "                   [--white MASK.png [--white-images LIST2.txt] --intensities-out RGB.txt] [--quiet] -o DIRS.txt\n\n"
    "Light calibration from a mirror sphere, as RTI tools do it. LIST.txt names one image per light\n"
    "(as spax fit-images reads them, a bracket per line too; paths relative to LIST.txt) in which a mirror sphere shows the\n"
    "light's highlight. The sphere is the disc of SPHERE_MASK.png (non-zero inside, soft edges read at\n"
    "half their level), or without a mask the circle that best fits the sphere's silhouette in the\n"
    "images' brightest values. Each image's highlight is the blob on the sphere with the most light\n"
    "(a dimmer second reflection is left out), its centre weighted by brightness so a clipped\n"
    "highlight counts by its area; its mirror direction is the light's. --camera: orthographic (the\n"
    "default: a long lens, parallel rays) or a pinhole of focal length F_PX pixels, principal point\n"
    "CX, CY (default the image centre). DIRS.txt: one 'x y z' per image toward the light, camera frame\n"
    "(x right, y up, z toward the camera), as spax fit-images --lights takes it, with # comments\n"
    "saying where each came from. --white MASK.png marks a matte white target in the same images (a\n"
    "sphere when the mask is a disc, else a card facing the camera); --intensities-out writes one\n"
    "'r g b' (or one value for grey images) per image: the light on the target, the median over its\n"
    "pixels of value / cos θi, so that dividing by it (fit-images --intensities) gives the target\n"
    "albedo 1. --white-images LIST2.txt: the target photographed on its own, one image per light in\n"
    "the same order (as the UW set's grey ball beside its chrome ball).\n";

// --camera: "ortho", "pinhole:F" or "pinhole:F,CX,CY" (pixels).
SphereCamera parse_camera_model(const std::string& text) {
  SphereCamera c;
  if (text == "ortho") return c;
  const std::string prefix = "pinhole:";
  if (text.rfind(prefix, 0) != 0)
    throw InputError("--camera '" + text + "': expected ortho, pinhole:F_PX or pinhole:F_PX,CX,CY (focal length and principal point in pixels)");
  const std::string rest = text.substr(prefix.size());
  const std::vector<double> v = parse_reals(rest, rest.find(',') == std::string::npos ? 1 : 3, "--camera pinhole:F_PX[,CX,CY]");
  if (!(v[0] > 0)) throw InputError("--camera '" + text + "': the focal length pinhole:F_PX must be positive");
  c.pinhole = true, c.focal_px = v[0];
  if (v.size() == 3) c.cx = v[1], c.cy = v[2];
  return c;
}

// The highlight's view: the largest channel, so a coloured light's highlight is as bright as it is.
GreyImage brightest_channel(const LightImage& im) {
  GreyImage g{im.width, im.height, std::vector<float>(im.width * im.height)};
  for (std::size_t p = 0; p < g.values.size(); ++p) {
    float v = im.values[p * im.channels];
    for (std::size_t c = 1; c < im.channels; ++c) v = std::max(v, im.values[p * im.channels + c]);
    g.values[p] = v;
  }
  return g;
}

}  // namespace

int run_lights(const std::vector<std::string>& argv) {
  const Args args(argv, 2,
                  {{"--sphere", true}, {"--mask", true}, {"--camera", true}, {"--white", true}, {"--white-images", true}, output_option("--intensities-out", OutputKind::File),
                   {"--quiet", false}, output_option("-o", OutputKind::File)},
                  "spax lights");
  if (args.help()) return std::cout << kLightsHelp, 0;
  if (!args.positional().empty()) throw InputError("spax lights: unexpected argument '" + args.positional()[0] + "' (see --help)");
  const std::filesystem::path list = args.required("--sphere"), out = args.required("-o");
  if (args.get("--white").has_value() != args.get("--intensities-out").has_value())
    throw InputError("spax lights: --white and --intensities-out go together (the target, and where its intensities go)");
  if (args.get("--white-images") && !args.get("--white")) throw InputError("spax lights: --white-images needs --white, the target's mask in them");
  const SphereCamera camera = parse_camera_model(args.get_or("--camera", "ortho"));
  const std::vector<LightSource> files = light_sources(list);
  if (files.empty()) throw InputError(list.string() + ": no images listed");

  // Every image of a list, all of one size and channel count.
  auto read_all = [](const std::vector<LightSource>& sources) {
    std::vector<LightImage> out;
    for (const LightSource& f : sources) {
      out.push_back(read_light_source(f));
      const LightImage& im = out.back();
      if (im.width != out[0].width || im.height != out[0].height || im.channels != out[0].channels)
        throw InputError(f.name() + ": " + std::to_string(im.width) + "x" + std::to_string(im.height) + "x" + std::to_string(im.channels) + ", but " +
                         sources[0].name() + " is " + std::to_string(out[0].width) + "x" + std::to_string(out[0].height) + "x" +
                         std::to_string(out[0].channels));
    }
    return out;
  };
  const std::vector<LightImage> images = read_all(files);
  std::vector<GreyImage> bright;
  for (const LightImage& im : images) bright.push_back(brightest_channel(im));

  SphereInImage sphere;
  std::string sphere_source;
  if (auto m = args.get("--mask")) {
    sphere = sphere_from_mask(read_mask(*m, images[0].width, images[0].height), camera, *m);
    sphere_source = "the mask " + std::filesystem::path(*m).filename().string();
  } else {
    sphere = sphere_from_silhouette(bright, camera, list.string());
    sphere_source = "the silhouette in the images";
  }

  std::string text = "# spax lights: the direction toward each light (x right, y up, z toward the camera), one per image of " +
                     list.filename().string() + "\n# sphere from " + sphere_source + ": centre " + format_fixed(sphere.image_x, 2) + ", " +
                     format_fixed(sphere.image_y, 2) + " px, radius " + format_fixed(sphere.image_radius_px, 2) + " px, edge RMS " +
                     format_fixed(sphere.edge_rms_px, 2) + " px; camera " + args.get_or("--camera", "ortho") + "\n";
  std::vector<Eigen::Vector3d> directions;
  for (std::size_t k = 0; k < images.size(); ++k) {
    const Highlight h = find_highlight(bright[k], sphere, files[k].name(), images[k].clip_level);
    if (!(h.direction.z() > 0))
      throw InputError(files[k].name() + ": the highlight at " + format_fixed(h.x_px, 1) + ", " + format_fixed(h.y_px, 1) + " px gives a light below the horizon (z = " +
                       format_fixed(h.direction.z(), 3) + "): is the highlight on the sphere's rim, or the camera model wrong?");
    directions.push_back(h.direction);
    text += format_fixed(h.direction.x(), 6) + " " + format_fixed(h.direction.y(), 6) + " " + format_fixed(h.direction.z(), 6) + "  # " + std::filesystem::path(files[k].name()).filename().string() +
            ": highlight at " + format_fixed(h.x_px, 2) + ", " + format_fixed(h.y_px, 2) + " px, " + std::to_string(h.pixels) + " px" +
            (h.clipped ? ", " + std::to_string(h.clipped) + " clipped" : std::string()) +
            (h.blobs > 1 ? ", " + std::to_string(h.blobs - 1) + " dimmer blob" + (h.blobs > 2 ? "s" : "") + " left out" : std::string()) + "\n";
  }

  std::string intensities;
  if (auto w = args.get("--white")) {
    // The target in the same images, or photographed on its own under the same lights.
    std::vector<LightSource> white_files = files;
    std::vector<LightImage> white_images;
    if (auto list2 = args.get("--white-images")) {
      white_files = light_sources(*list2);
      if (white_files.size() != files.size())
        throw InputError(*list2 + ": " + std::to_string(white_files.size()) + " images for the " + std::to_string(files.size()) + " lights of " + list.string());
      white_images = read_all(white_files);
    }
    const std::vector<LightImage>& on_white = white_images.empty() ? images : white_images;
    const WhiteTarget target = white_target(read_mask(*w, on_white[0].width, on_white[0].height), camera, *w);
    intensities = "# spax lights: the light on the white target of " + std::filesystem::path(*w).filename().string() + " (" +
                  (target.is_sphere ? "a sphere" : "a card facing the camera") + ", " + std::to_string(target.pixels.size()) +
                  " px), per channel: dividing by it gives the target albedo 1\n";
    for (std::size_t k = 0; k < on_white.size(); ++k) {
      for (std::size_t c = 0; c < on_white[k].channels; ++c) {
        if (c) intensities += ' ';
        intensities += format_fixed(white_intensity(target, channel_of(on_white[k], c), directions[k], white_files[k].name()), 6);
      }
      intensities += "  # " + std::filesystem::path(white_files[k].name()).filename().string() + "\n";
    }
  }
  // Both files or neither: the intensities are staged until the directions are in place.
  std::optional<AtomicOutput> intensities_out;
  if (auto i = args.get("--intensities-out")) {
    intensities_out.emplace(*i);
    write_file_atomically(intensities_out->temporary(), intensities);
  }
  write_file_atomically(out, text);
  if (intensities_out) intensities_out->commit();
  if (!args.flag("--quiet"))
    std::cout << out.string() << ": " << directions.size() << " light directions from a sphere of radius " << format_fixed(sphere.image_radius_px, 1)
              << " px (edge RMS " << format_fixed(sphere.edge_rms_px, 2) << " px)\n";
  return 0;
}

}  // namespace spax::cli
