// DichromaticBlinnPhong: the dichromatic backend's representation, per texel
// f = kd(λ)/π + ks(λ) (n·h)^Ke with a shading normal; kd, ks on a grid.
#pragma once
#include "render/material/lambert_lobe_maps.hpp"

namespace spax {

class DichromaticBlinnPhong final : public LambertLobeMaps {
public:
  DichromaticBlinnPhong(std::size_t width, std::size_t height, WavelengthGrid grid);

  std::string type() const override { return "dichromatic-blinn-phong"; }
  void weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const override;

  BigBuffer<float> exponent;  // Ke per texel

  // Throws InputError naming the map and texel if a value is NaN or out of range.
  void validate() const;
};

}  // namespace spax
