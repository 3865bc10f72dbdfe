// `spax hdr merge IMG... --exposure-times T... [--response linear|debevec|robertson]
// [--response-out CURVE.csv] -o OUT.exr`: brackets of a photograph → one linear HDR image.
#include <cmath>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "formats/atomic_file.hpp"
#include "formats/image_input.hpp"
#include "formats/spectral_exr.hpp"
#include "formats/text_lines.hpp"
#include "spectral/camera_response.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kMergeHelp =
    "usage: spax hdr merge IMG... --exposure-times T... [--response linear|debevec|robertson]\n"
    "                      [--response-out CURVE.csv] -o OUT.exr\n\n"
    "Merges exposure brackets (8- or 16-bit grey or RGB PNG, in increasing exposure) into one linear\n"
    "HDR image: channel Y, or R, G, B. --response linear (default) takes the values as linear;\n"
    "debevec (Debevec & Malik 1997) or robertson (Robertson et al. 2003) recover the camera's\n"
    "response from the brackets first (debevec is the more reliable: with one constant ratio\n"
    "between exposures Robertson's alternation drifts). Values within 2 % of 0 or of the maximum\n"
    "never count. CURVE.csv: a header, then one row per pixel value, value,g (grey) or\n"
    "value,g_r,g_g,g_b, g the natural log of the exposure in OUT.exr's units that gives that value.\n";

// The per-channel planes of an interleaved image.
std::vector<std::vector<std::uint16_t>> planes(const StoredImage& image) {
  std::vector<std::vector<std::uint16_t>> out(image.channels, std::vector<std::uint16_t>(image.width * image.height));
  for (std::size_t p = 0; p < image.width * image.height; ++p)
    for (std::size_t c = 0; c < image.channels; ++c) out[c][p] = image.values[p * image.channels + c];
  return out;
}

int run_merge(const std::vector<std::string>& argv) {
  const Args args(argv, 3, {{"--exposure-times", true, 1000}, {"--response", true}, {"--response-out", true}, {"-o", true}}, "spax hdr merge");
  if (args.help()) return std::cout << kMergeHelp, 0;
  const std::vector<std::string>& files = args.positional();
  const std::filesystem::path out = args.required("-o");
  if (files.size() < 2) throw InputError("spax hdr merge: give at least two bracketed images (see --help)");
  std::vector<double> times;
  for (const std::string& t : args.values("--exposure-times")) times.push_back(parse_real(t, "--exposure-times"));
  if (times.size() != files.size())
    throw InputError("--exposure-times: " + std::to_string(times.size()) + " times for " + std::to_string(files.size()) + " images");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!(times[i] > 0)) throw InputError(files[i] + ": exposure time " + format_number(times[i]) + " s must be positive");
    if (i > 0 && !(times[i] > times[i - 1]))
      throw InputError(files[i] + ": exposure " + format_number(times[i]) + " s is not longer than " + files[i - 1] + "'s " +
                       format_number(times[i - 1]) + " s; give the images in increasing exposure");
  }
  const std::string method = args.get_or("--response", "linear");
  if (method != "linear" && method != "debevec" && method != "robertson")
    throw InputError("--response '" + method + "': use linear, debevec or robertson");

  std::vector<StoredImage> images;
  for (const std::string& f : files) {
    images.push_back(read_png(f));
    const StoredImage& a = images.front(), &b = images.back();
    if (b.width != a.width || b.height != a.height || b.channels != a.channels || b.bits != a.bits)
      throw InputError(f + ": " + std::to_string(b.width) + "x" + std::to_string(b.height) + ", " + std::to_string(b.channels) +
                       " channel(s), " + std::to_string(b.bits) + "-bit, but " + files[0] + " is " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + ", " + std::to_string(a.channels) + " channel(s), " + std::to_string(a.bits) + "-bit");
  }
  const std::size_t channels = images[0].channels, levels = images[0].bits == 8 ? 256 : 65536;
  const std::size_t pixels = images[0].width * images[0].height;
  std::vector<std::vector<std::vector<std::uint16_t>>> split;  // [image][channel][pixel]
  for (const StoredImage& image : images) split.push_back(planes(image));

  std::vector<CameraResponse> curves;
  ChannelImage merged{images[0].width, images[0].height, {}, std::vector<float>(pixels * channels)};
  merged.channels = channels == 1 ? std::vector<std::string>{"Y"} : std::vector<std::string>{"R", "G", "B"};
  std::size_t unusable = 0;
  for (std::size_t c = 0; c < channels; ++c) {
    std::vector<ResponseBracket> brackets;
    for (std::size_t i = 0; i < images.size(); ++i) brackets.push_back({split[i][c], times[i]});
    const CameraResponse curve = method == "linear"   ? linear_response(levels)
                                 : method == "debevec" ? recover_response_debevec(brackets, levels)
                                                       : recover_response_robertson(brackets, levels);
    const ResponseMerge m = merge_with_response(brackets, curve);
    if (m.unusable == pixels)
      throw InputError("spax hdr merge: every pixel of channel " + merged.channels[c] + " is clipped or black in every image (" + files.front() +
                       " … " + files.back() + ")");
    unusable = std::max(unusable, m.unusable);
    for (std::size_t p = 0; p < pixels; ++p) merged.values[p * channels + c] = m.irradiance[p];
    curves.push_back(curve);
  }
  if (auto curve_path = args.get("--response-out")) {
    std::string csv = channels == 1 ? "value,g\n" : "value,g_r,g_g,g_b\n";
    for (std::size_t z = 0; z < levels; ++z) {
      csv += std::to_string(z);
      for (const CameraResponse& r : curves) csv.append(",").append(detail::shortest_number(r.g[z]));
      csv += "\n";
    }
    write_file_atomically(*curve_path, csv);
  }
  write_channel_exr(out, merged);
  std::cout << "merged " << files.size() << " exposures of " << merged.width << "x" << merged.height << " (" << method << " response) into "
            << out.string();
  if (unusable) std::cout << "; " << unusable << " pixels clipped or black in every image (bounds)";
  std::cout << "\n";
  return 0;
}

}  // namespace

int run_hdr(const std::vector<std::string>& argv) {
  if (argv.size() >= 3 && argv[2] == "merge") return run_merge(argv);
  if (argv.size() < 3 || argv[2] == "--help" || argv[2] == "-h") return std::cout << kMergeHelp, argv.size() < 3 ? 2 : 0;
  throw InputError("spax hdr: unknown subcommand '" + argv[2] + "' (spax hdr merge ...)");
}

}  // namespace spax::cli
