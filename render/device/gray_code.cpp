#include "render/device/gray_code.hpp"

#include <cstdio>

#include "spectral/error.hpp"

namespace spax {
namespace {
int bits_for(std::uint32_t n) {
  int bits = 0;
  while ((std::uint64_t(1) << bits) < n) ++bits;
  return bits;
}
}  // namespace

std::string GrayCodePattern::name() const {
  if (kind == Kind::White) return "white";
  if (kind == Kind::Black) return "black";
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%s%02d%s", kind == Kind::Column ? "col" : "row", bit, inverse ? "i" : "");
  return buffer;
}

GrayCodePatterns::GrayCodePatterns(std::uint32_t width, std::uint32_t height)
    : width_(width), height_(height), column_bits_(bits_for(width)), row_bits_(bits_for(height)) {
  if (width == 0 || height == 0 || width > 65536 || height > 65536)
    throw InputError("projector resolution " + std::to_string(width) + "x" + std::to_string(height) + " must be 1..65536 per side");
}

GrayCodePattern GrayCodePatterns::pattern(std::size_t index) const {
  if (index >= count()) throw std::out_of_range("Gray-code pattern index");
  if (index == 0) return {GrayCodePattern::Kind::White, 0, false};
  if (index == 1) return {GrayCodePattern::Kind::Black, 0, false};
  const std::size_t k = (index - 2) / 2;
  const bool inverse = (index - 2) % 2 == 1;
  if (k < static_cast<std::size_t>(column_bits_)) return {GrayCodePattern::Kind::Column, column_bits_ - 1 - static_cast<int>(k), inverse};
  return {GrayCodePattern::Kind::Row, row_bits_ - 1 - static_cast<int>(k - static_cast<std::size_t>(column_bits_)), inverse};
}

bool GrayCodePatterns::lit(std::size_t index, std::uint32_t x, std::uint32_t y) const {
  const GrayCodePattern p = pattern(index);
  switch (p.kind) {
    case GrayCodePattern::Kind::White: return true;
    case GrayCodePattern::Kind::Black: return false;
    case GrayCodePattern::Kind::Column: return (((gray_encode(x) >> p.bit) & 1u) != 0) != p.inverse;
    case GrayCodePattern::Kind::Row: break;
  }
  return (((gray_encode(y) >> p.bit) & 1u) != 0) != p.inverse;
}

}  // namespace spax
