// `spax patterns --projector WxH -o DIR`: the Gray-code pattern set as PNGs for a real projector.
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "formats/images/image_output.hpp"
#include "render/device/gray_code.hpp"
#include "spectral/error.hpp"

namespace spax::cli {

int run_patterns(const std::vector<std::string>& argv) {
  const Args args(argv, 2, {{"--projector", true}, output_option("-o", OutputKind::Folder)}, "spax patterns");
  if (args.help()) {
    std::cout << "usage: spax patterns --projector WxH -o DIR\n\n"
                 "Writes the Gray-code structured-light set for a WxH projector as 8-bit PNGs, in projection order:\n"
                 "00_white.png, 01_black.png, then each column bit from the most significant with its inverse\n"
                 "(02_col09.png, 03_col09i.png, ...), then the row bits: 2(ceil(log2 W) + ceil(log2 H)) + 2 images.\n";
    return 0;
  }
  const auto [w, h] = parse_size(args.required("--projector"), "--projector");
  const GrayCodePatterns patterns(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
  const std::filesystem::path dir = args.required("-o");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": cannot create the output folder");
  std::vector<std::uint8_t> image(w * h);
  for (std::size_t i = 0; i < patterns.count(); ++i) {
    for (std::uint32_t y = 0; y < h; ++y)
      for (std::uint32_t x = 0; x < w; ++x) image[y * w + x] = patterns.lit(i, x, y) ? 255 : 0;
    char name[32];
    std::snprintf(name, sizeof name, "%02zu_%s.png", i, patterns.pattern(i).name().c_str());
    write_png_grey(dir / name, w, h, image);
  }
  std::cout << patterns.count() << " patterns for a " << w << "x" << h << " projector in " << dir.string() << "\n";
  return 0;
}

}  // namespace spax::cli
