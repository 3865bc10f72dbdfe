// Gray-code structured light patterns (REFERENCE.md §3): all-white, all-black, then each column
// bit and each row bit (most significant first) followed by its inverse — 2(⌈log₂W⌉ + ⌈log₂H⌉) + 2
// images. The projector side of the virtual scanner; decoding on camera frames is fit/'s.
#pragma once
#include <cstdint>
#include <string>

namespace spax {

inline std::uint32_t gray_encode(std::uint32_t binary) { return binary ^ (binary >> 1); }
// XOR-prefix of the bits back to binary.
inline std::uint32_t gray_decode(std::uint32_t gray) {
  for (std::uint32_t shift = 1; shift < 32; shift <<= 1) gray ^= gray >> shift;
  return gray;
}

struct GrayCodePattern {
  enum class Kind { White, Black, Column, Row } kind;
  int bit = 0;           // for Column and Row: bit index, most significant = bits − 1
  bool inverse = false;
  std::string name() const;  // "white", "black", "col09", "col09i", "row03", ...
};

class GrayCodePatterns {
public:
  GrayCodePatterns(std::uint32_t width, std::uint32_t height);  // InputError for 0 or > 65536
  std::uint32_t width() const { return width_; }
  std::uint32_t height() const { return height_; }
  int column_bits() const { return column_bits_; }
  int row_bits() const { return row_bits_; }
  std::size_t count() const { return 2 * static_cast<std::size_t>(column_bits_ + row_bits_) + 2; }

  GrayCodePattern pattern(std::size_t index) const;
  // Whether projector pixel (x, y) is lit in pattern `index`.
  bool lit(std::size_t index, std::uint32_t x, std::uint32_t y) const;

private:
  std::uint32_t width_, height_;
  int column_bits_, row_bits_;
};

}  // namespace spax
