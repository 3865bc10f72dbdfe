// ReflectanceToRgb: the linear RGB an RGB pipeline assigns to a reflectance seen under one
// illuminant, with the perfect reflecting diffuser at exactly (1, 1, 1).
#pragma once
#include <span>
#include <vector>

#include <Eigen/Core>

#include "spectral/colorimetry.hpp"
#include "spectral/rgb_space.hpp"

namespace spax {

struct ReflectanceToRgb {
  WavelengthGrid grid;
  std::vector<double> r, g, b;  // rgb(ρ) = Σ_k w(λ_k) ρ(λ_k)

  // from_xyz · XYZ(ρ) / Y_white, then each channel scaled so the white is (1, 1, 1): a von Kries
  // step in RGB that absorbs the small difference between the tabulated illuminant's white and
  // the space's rounded white chromaticity.
  static ReflectanceToRgb make(const RgbSpace& space, const TristimulusWeights& weights);

  Eigen::Vector3d rgb(std::span<const double> reflectance) const;
};

}  // namespace spax
