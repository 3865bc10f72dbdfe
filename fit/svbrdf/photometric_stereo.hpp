// Photometric stereo from the sample store: per texel, the Lambertian b = ρ n that best explains
// one band's samples (value = b · ωi), refitted after dropping highlights and other outliers.
// It seeds the SVBRDF fit's normals.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fit/samples/sample_store.hpp"

namespace spax {

struct PhotometricNormals {
  std::vector<Eigen::Vector3f> normal;  // unit, holder frame; (0, 0, 1) where not solved
  std::vector<float> albedo;            // ρ = |b| (the band's reflectance factor)
  std::vector<std::uint8_t> solved;     // 1 where at least 6 samples in 3 well-spread directions remained
  std::vector<float> residual;          // RMS of value − b · ωi over the samples kept, over ρ (0 where not solved)
  // The normal's standard error per tangent axis in radians: σ² tr(P (LᵀL)⁻¹ P) / (2ρ²), L the
  // lights kept, P the projection onto the tangent plane, σ² the residual variance of every lit
  // sample, the dropped highlights and shadows included (the model's misfit, not only noise).
  std::vector<float> normal_sigma;
};

// Weighted least squares (weights 1 / variance); then three rounds that drop samples more than
// `outlier_sigmas` robust σ above the fit (highlights) or below it (unmodelled shadows).
PhotometricNormals photometric_stereo(const SampleStore& store, std::uint16_t band, double outlier_sigmas = 2.5);

}  // namespace spax
