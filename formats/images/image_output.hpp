// Writing display images: 8-bit RGB (or RGBA, grey) PNG through libpng, atomically. (Float images go through
// formats/material/spectral_exr.hpp.)
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace spax {

// rgb: width × height × 3 bytes, row 0 at the top.
void write_png(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb);
// rgba: width × height × 4 bytes (straight alpha).
void write_png_rgba(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgba);
// grey: width × height bytes.
void write_png_grey(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey);

}  // namespace spax
