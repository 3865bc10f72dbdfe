// DichromaticBlinnPhong: the dichromatic backend's representation, per texel
// f = kd(λ)/π + ks(λ) (n·h)^Ke with a shading normal; kd, ks on a grid.
#pragma once
#include <Eigen/Core>

#include "render/representation.hpp"
#include "spectral/big_buffer.hpp"

namespace spax {

class DichromaticBlinnPhong final : public Representation {
public:
  DichromaticBlinnPhong(std::size_t width, std::size_t height, WavelengthGrid grid);

  std::string type() const override { return "dichromatic-blinn-phong"; }
  const WavelengthGrid& grid() const override { return grid_; }
  std::size_t width() const override { return width_; }
  std::size_t height() const override { return height_; }
  std::size_t basis_count() const override { return 2; }  // kd, ks
  std::span<const float> basis(std::size_t x, std::size_t y, std::size_t j) const override;
  void weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const override;

  // Texel-major maps; kd and ks hold grid().count floats per texel.
  BigBuffer<float> kd, ks, exponent;
  BigBuffer<Eigen::Vector3f> normal;  // in the heightfield's surface frame; (0, 0, 1) = none

  std::size_t index(std::size_t x, std::size_t y) const { return y * width_ + x; }
  // Throws InputError naming the map and texel if a value is NaN or out of range.
  void validate() const;

private:
  std::size_t width_, height_;
  WavelengthGrid grid_;
};

}  // namespace spax
