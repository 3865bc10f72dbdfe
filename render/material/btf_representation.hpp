// A DFMF BTF as a representation (type "btf-dfmf"): per texel and pair of sampled view and
// light directions, the decoded channel values; between directions, linear over the ring
// sampling (render/material/btf_sampling.hpp), in values, not in the decorrelated channels (between
// texels, the renderer's texture filter).
// The channels become spectra through a basis shared by all texels (one spectrum per channel:
// a scan's band reconstruction, an RGB upsampling, or hat functions at wavelengths), so a
// channel's value is the weight of its basis spectrum, in the units of π f (cos θi divided out
// when the data include it).
#pragma once
#include <Eigen/Core>

#include "render/material/btf_dfmf.hpp"
#include "render/material/representation.hpp"

namespace spax {

class BtfDfmfRepresentation final : public Representation {
public:
  // basis: grid.count × channels. InputError if the BTF is inconsistent or the basis does not match.
  BtfDfmfRepresentation(DfmfBtf btf, const WavelengthGrid& grid, Eigen::MatrixXf basis);

  std::string type() const override { return "btf-dfmf"; }
  const WavelengthGrid& grid() const override { return grid_; }
  std::size_t width() const override { return btf_.width; }
  std::size_t height() const override { return btf_.height; }
  std::size_t basis_count() const override { return btf_.channels.size(); }
  std::span<const float> basis(std::size_t, std::size_t, std::size_t j) const override {
    return {basis_.data() + j * grid_.count, grid_.count};
  }
  void weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const override;

  const DfmfBtf& btf() const { return btf_; }
  const DirectionInterpolation& view_sampling() const { return views_; }
  const DirectionInterpolation& light_sampling() const { return lights_; }
  // grid.count × channels
  const Eigen::MatrixXf& spectral_basis() const { return basis_; }
  // The factor each sampled light's decoded values are multiplied by: 1 / cos θ when the data
  // include the cosine, else 1.
  const std::vector<float>& light_scales() const { return light_cosine_; }
  // The decoded channel values at texel t for directions in the local frame (π f, not yet / π).
  void values(std::size_t t, const Vec3& wi, const Vec3& wo, std::span<double> out) const;

private:
  DfmfBtf btf_;
  WavelengthGrid grid_;
  Eigen::MatrixXf basis_;  // column-major: channel j's spectrum is contiguous
  DirectionInterpolation views_, lights_;
  std::vector<float> light_cosine_;  // 1 / cos θ of each sampled light when the data include it, else 1
};

}  // namespace spax
