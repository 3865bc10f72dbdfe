#include "formats/images/image_input.hpp"

#include <png.h>

#include <cstdio>
#include <string>

#include "spectral/error.hpp"

namespace spax {
namespace {

void on_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Decodes into `out`; returns an empty string or libpng's complaint. libpng reports errors by
// longjmp, so every buffer lives in the caller's frame and nothing here has a destructor.
std::string decode(FILE* file, StoredImage& out, std::vector<std::uint8_t>& bytes, std::vector<png_bytep>& rows, std::string& complaint) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &complaint, on_error, on_warning);
  if (!png) return "out of memory";
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    return complaint.empty() ? "not a readable PNG" : complaint;
  }
  png_init_io(png, file);
  png_set_user_limits(png, 65536, 65536);
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  if (colour != PNG_COLOR_TYPE_GRAY && colour != PNG_COLOR_TYPE_RGB) {
    png_destroy_read_struct(&png, &info, nullptr);
    return colour & PNG_COLOR_MASK_ALPHA ? "has an alpha channel; give grey or RGB images" : "is a palette image; give grey or RGB images";
  }
  if (depth != 8 && depth != 16) {
    png_destroy_read_struct(&png, &info, nullptr);
    return "has " + std::to_string(depth) + "-bit samples; give 8- or 16-bit images";
  }
  if (depth == 16) png_set_swap(png);  // PNG is big-endian; read straight into uint16_t
  out.width = png_get_image_width(png, info);
  out.height = png_get_image_height(png, info);
  out.channels = colour == PNG_COLOR_TYPE_RGB ? 3 : 1;
  out.bits = depth;
  png_read_update_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  bytes.resize(row_bytes * out.height);
  rows.resize(out.height);
  for (std::size_t y = 0; y < out.height; ++y) rows[y] = bytes.data() + y * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  const std::size_t samples = out.width * out.height * out.channels;
  out.values.resize(samples);
  if (depth == 8)
    for (std::size_t i = 0; i < samples; ++i) out.values[i] = bytes[i];
  else
    for (std::size_t i = 0; i < samples; ++i) out.values[i] = static_cast<std::uint16_t>(bytes[2 * i] | (bytes[2 * i + 1] << 8));
  return "";
}

}  // namespace

StoredImage read_png(const std::filesystem::path& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw InputError(path.string() + ": cannot open");
  std::uint8_t signature[8] = {};
  const bool is_png = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
  if (!is_png) {
    std::fclose(file);
    throw InputError(path.string() + ": not a PNG file");
  }
  std::rewind(file);
  StoredImage image;
  std::vector<std::uint8_t> bytes;
  std::vector<png_bytep> rows;
  std::string complaint;
  const std::string problem = decode(file, image, bytes, rows, complaint);
  std::fclose(file);
  if (!problem.empty()) throw InputError(path.string() + ": " + problem);
  return image;
}

}  // namespace spax
