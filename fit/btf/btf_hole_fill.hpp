// Hole filling for resampled BTFs: a non-negative basis (weighted NMF by multiplicative updates,
// the confidence as the weight) learned from the best-covered texels' ABRDFs in the reference
// band; every texel's ABRDF projected onto it by confidence-weighted non-negative least squares
// with a prior toward the mean ABRDF (scaled to the texel) whose weight grows as confidence
// falls; the projection blended with the interpolant by confidence (rows measured well enough
// keep the interpolant). Other bands keep their ratio to the reference band.
#pragma once
#include <cstddef>

#include <Eigen/Core>

#include "fit/btf/btf_resample.hpp"

namespace spax {

struct HoleFillOptions {
  std::size_t components = 8;
  int iterations = 40;
  double prior = 0.1;  // the mean-ABRDF prior's weight at confidence 0 (relative to a measured row's 1)
  // Rows at least this confident keep their interpolant; below, the projection blends in
  // linearly (all of it at confidence 0). A low-rank basis cannot beat the measurement itself.
  double trusted = 0.25;
};

class BtfHoleFiller {
public:
  // `training`: resampled texels to learn the basis from (the caller picks well-covered ones),
  // with all bands or only the reference band.
  BtfHoleFiller(const ResampledBlock& training, std::size_t reference_band, const HoleFillOptions& options = {});
  // Fills every texel of `block` in place, on all cores.
  void fill(ResampledBlock& block) const;
  // The weighted NMF's relative error on the training texels' confident rows.
  double training_error() const { return training_error_; }

private:
  void fill_texel(float* values, const float* confidence, std::size_t bands) const;

  std::size_t reference_;
  HoleFillOptions options_;
  Eigen::MatrixXf basis_;  // rows × components, non-negative
  Eigen::VectorXf mean_;   // rows
  double training_error_ = 0;
};

}  // namespace spax
