#include "formats/images/image_output.hpp"

#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "formats/base/atomic_file.hpp"
#include "spectral/error.hpp"

namespace spax {

// libpng reports errors by longjmp; nothing in this function lives across the setjmp.
static bool encode_png(FILE* file, std::size_t width, std::size_t height, int channels, const std::uint8_t* rgb) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  for (std::size_t y = 0; y < height; ++y) png_write_row(png, rgb + y * width * static_cast<std::size_t>(channels));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

static void write_png_channels(const std::filesystem::path& path, std::size_t width, std::size_t height, int channels,
                               const std::vector<std::uint8_t>& pixels) {
  if (pixels.size() != width * height * static_cast<std::size_t>(channels)) throw std::invalid_argument("write_png: buffer size");
  AtomicOutput tmp(path);
  FILE* file = std::fopen(tmp.temporary().c_str(), "wb");
  if (!file) throw InputError(path.string() + ": cannot write");
  bool ok = encode_png(file, width, height, channels, pixels.data());
  ok = (std::fflush(file) == 0) && ok;
  ok = (std::fclose(file) == 0) && ok;
  if (!ok) throw InputError(path.string() + ": writing the PNG failed");
  tmp.commit();
}

void write_png(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb) {
  write_png_channels(path, width, height, 3, rgb);
}

void write_png_rgba(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgba) {
  write_png_channels(path, width, height, 4, rgba);
}

void write_png_grey(const std::filesystem::path& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& grey) {
  write_png_channels(path, width, height, 1, grey);
}

}  // namespace spax
