// LambertLobeMaps: what every Lambert + specular-lobe representation holds per texel — kd(λ) and
// ks(λ) on a grid (the two spectral bases) and a shading normal — so the SVBRDF and the
// dichromatic model add only their lobe's parameters and weights.
#pragma once
#include <string>

#include <Eigen/Core>

#include "render/material/representation.hpp"
#include "spectral/big_buffer.hpp"

namespace spax {

class LambertLobeMaps : public Representation {
public:
  const WavelengthGrid& grid() const override { return grid_; }
  std::size_t width() const override { return width_; }
  std::size_t height() const override { return height_; }
  std::size_t basis_count() const override { return 2; }  // kd, ks
  std::span<const float> basis(std::size_t x, std::size_t y, std::size_t j) const override;
  Vec3 shading_normal(std::size_t x, std::size_t y) const override { return normal[index(x, y)].cast<double>().normalized(); }

  // Texel-major maps; kd and ks hold grid().count floats per texel.
  BigBuffer<float> kd, ks;
  BigBuffer<Eigen::Vector3f> normal;  // in the heightfield's surface frame; (0, 0, 1) = none

  std::size_t index(std::size_t x, std::size_t y) const { return y * width_ + x; }

protected:
  // Maps zero, normals (0, 0, 1).
  LambertLobeMaps(std::size_t width, std::size_t height, WavelengthGrid grid);
  // Takes maps already read; std::invalid_argument if their sizes do not match.
  LambertLobeMaps(std::size_t width, std::size_t height, WavelengthGrid grid, BigBuffer<float> kd, BigBuffer<float> ks,
                  BigBuffer<Eigen::Vector3f> normal);

  // InputError "<kind> map '<map>' at texel (x, y): <value> <rule>".
  [[noreturn]] void fail(const char* kind, const char* map, std::size_t texel, double value, const char* rule) const;
  // kd and ks finite (and ≥ 0 when asked), normals finite and facing up.
  void validate_common(const char* kind, bool non_negative) const;

  std::size_t width_, height_;
  WavelengthGrid grid_;
};

}  // namespace spax
