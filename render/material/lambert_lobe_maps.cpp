#include "render/material/lambert_lobe_maps.hpp"

#include <cmath>
#include <stdexcept>

#include "spectral/error.hpp"

namespace spax {

LambertLobeMaps::LambertLobeMaps(std::size_t width, std::size_t height, WavelengthGrid grid)
    : kd(width * height * grid.count, 0.f),
      ks(width * height * grid.count, 0.f),
      normal(width * height, Eigen::Vector3f(0, 0, 1)),
      width_(width),
      height_(height),
      grid_(grid) {}

LambertLobeMaps::LambertLobeMaps(std::size_t width, std::size_t height, WavelengthGrid grid, BigBuffer<float> kd_map, BigBuffer<float> ks_map,
                                 BigBuffer<Eigen::Vector3f> normal_map)
    : kd(std::move(kd_map)), ks(std::move(ks_map)), normal(std::move(normal_map)), width_(width), height_(height), grid_(grid) {
  const std::size_t n = width * height;
  if (kd.size() != n * grid.count || ks.size() != n * grid.count || normal.size() != n)
    throw std::invalid_argument("LambertLobeMaps: maps do not match " + std::to_string(width) + "x" + std::to_string(height));
}

std::span<const float> LambertLobeMaps::basis(std::size_t x, std::size_t y, std::size_t j) const {
  const BigBuffer<float>& map = j == 0 ? kd : ks;
  return std::span<const float>(map).subspan(index(x, y) * grid_.count, grid_.count);
}

void LambertLobeMaps::fail(const char* kind, const char* map, std::size_t t, double value, const char* rule) const {
  throw InputError(std::string(kind) + " map '" + map + "' at texel (" + std::to_string(t % width_) + ", " + std::to_string(t / width_) +
                   "): " + format_number(value) + " " + rule);
}

void LambertLobeMaps::validate_common(const char* kind, bool non_negative) const {
  const char* rule = non_negative ? "must be finite and >= 0" : "must be finite";
  for (std::size_t t = 0; t < width_ * height_; ++t) {
    if (!(normal[t].allFinite() && normal[t].z() > 0)) fail(kind, "normal", t, normal[t].z(), "must be finite, facing up");
    for (std::size_t k = 0; k < grid_.count; ++k) {
      const float d = kd[t * grid_.count + k], s = ks[t * grid_.count + k];
      if (!std::isfinite(d) || (non_negative && d < 0)) fail(kind, "kd", t, d, rule);
      if (!std::isfinite(s) || (non_negative && s < 0)) fail(kind, "ks", t, s, rule);
    }
  }
}

}  // namespace spax
