// SvbrdfWard: per-texel Lambert + anisotropic Ward, f = kd/π + ks · F · f_s/ρs, with kd(λ),
// ks(λ) on a grid, αx, αy, φ, F0 (Schlick, when on) and a shading normal per texel.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "render/material/lambert_lobe_maps.hpp"
#include "render/brdf/ward.hpp"
#include "spectral/big_buffer.hpp"

namespace spax {

class SvbrdfWard final : public LambertLobeMaps {
public:
  SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel);
  // Takes maps already read (readers use this to avoid filling maps they then replace).
  struct Maps {
    BigBuffer<float> kd, ks, alpha_x, alpha_y, phi, f0;
    BigBuffer<Eigen::Vector3f> normal;
  };
  SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel, Maps maps);

  std::string type() const override { return "svbrdf-ward"; }
  void weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const override;

  WardVariant variant() const { return variant_; }
  bool fresnel() const { return fresnel_; }

  BigBuffer<float> alpha_x, alpha_y, phi, f0;  // per texel

  // Throws InputError naming the map and texel if any parameter is NaN or out of its range.
  void validate() const;

private:
  WardVariant variant_;
  bool fresnel_;
};

}  // namespace spax
