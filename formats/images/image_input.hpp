// Reading users' bracketed photographs: 8- or 16-bit grey or RGB PNG (libpng), values as stored
// (no gamma or colour conversion: the response recovery wants the camera's numbers).
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace spax {

struct StoredImage {
  std::size_t width = 0, height = 0, channels = 0;  // channels 1 or 3
  int bits = 0;                                     // 8 or 16
  std::vector<std::uint16_t> values;                // interleaved, row 0 at the top
};

// InputError naming the file for anything that is not a readable 8/16-bit grey or RGB PNG
// (alpha, palette and sub-byte images are refused, not converted).
StoredImage read_png(const std::filesystem::path& path);

}  // namespace spax
