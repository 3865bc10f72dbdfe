// SvbrdfWard: per-texel Lambert + anisotropic Ward, f = kd/π + ks · F · f_s/ρs, with kd(λ),
// ks(λ) on a grid, αx, αy, φ, F0 (Schlick, when on) and a shading normal per texel.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "render/representation.hpp"
#include "render/ward.hpp"
#include "spectral/big_buffer.hpp"

namespace spax {

class SvbrdfWard final : public Representation {
public:
  SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel);
  // Takes maps already read (readers use this to avoid filling maps they then replace).
  struct Maps {
    BigBuffer<float> kd, ks, alpha_x, alpha_y, phi, f0;
    BigBuffer<Eigen::Vector3f> normal;
  };
  SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel, Maps maps);

  std::string type() const override { return "svbrdf-ward"; }
  const WavelengthGrid& grid() const override { return grid_; }
  std::size_t width() const override { return width_; }
  std::size_t height() const override { return height_; }
  std::size_t basis_count() const override { return 2; }  // kd, ks
  std::span<const float> basis(std::size_t x, std::size_t y, std::size_t j) const override;
  void weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const override;

  WardVariant variant() const { return variant_; }
  bool fresnel() const { return fresnel_; }

  // Texel-major maps; kd and ks hold grid().count floats per texel.
  BigBuffer<float> kd, ks;
  BigBuffer<float> alpha_x, alpha_y, phi, f0;
  BigBuffer<Eigen::Vector3f> normal;  // in the heightfield's local frame; (0, 0, 1) = none

  std::size_t index(std::size_t x, std::size_t y) const { return y * width_ + x; }
  // Throws InputError naming the map and texel if any parameter is NaN or out of its range.
  void validate() const;

private:
  std::size_t width_, height_;
  WavelengthGrid grid_;
  WardVariant variant_;
  bool fresnel_;
};

}  // namespace spax
