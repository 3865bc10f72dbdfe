// Writing images: PNG (8-bit RGB) and OpenEXR (float channels) through OpenImageIO, each
// atomically (temporary name with the same extension, then rename).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace spax {

// rgb: width × height × 3 bytes, row 0 at the top.
void write_png(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb);

// Float channels, interleaved (width × height × channels.size()), e.g. {"X", "Y", "Z"}.
void write_exr(const std::filesystem::path& path, std::size_t width, std::size_t height,
               const std::vector<std::string>& channels, const std::vector<float>& pixels);

}  // namespace spax
