#include "spectral/spectral_reconstruction.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

SpectralReconstruction::SpectralReconstruction(const WavelengthGrid& grid, const Eigen::MatrixXd& sensitivity, double smoothness)
    : grid_(grid), sensitivity_(sensitivity) {
  const Eigen::Index k = static_cast<Eigen::Index>(grid.count);
  if (sensitivity.cols() != k || sensitivity.rows() < 1)
    throw InputError("spectral reconstruction: " + std::to_string(sensitivity.cols()) + " sensitivity samples for a grid of " +
                     std::to_string(grid.count));
  if (!(smoothness > 0 && std::isfinite(smoothness))) throw InputError("spectral reconstruction: smoothness must be positive");
  for (Eigen::Index b = 0; b < sensitivity_.rows(); ++b) {
    const double sum = sensitivity_.row(b).sum();
    if (!(sum > 0) || sensitivity_.row(b).minCoeff() < 0)
      throw InputError("spectral reconstruction: band " + std::to_string(b + 1) + " has no positive sensitivity on the grid");
    sensitivity_.row(b) /= sum;
  }
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(k - 2, k);
  for (Eigen::Index i = 0; i + 2 < k; ++i) d(i, i) = 1, d(i, i + 1) = -2, d(i, i + 2) = 1;
  const Eigen::MatrixXd data = sensitivity_.transpose() * sensitivity_;
  Eigen::MatrixXd prior = d.transpose() * d;
  if (sensitivity_.rows() < 2) {
    // One band leaves a ramp the curvature prior does not see and the band does not measure (the
    // system is singular): the first differences pick the flattest, a constant spectrum.
    Eigen::MatrixXd d1 = Eigen::MatrixXd::Zero(k - 1, k);
    for (Eigen::Index i = 0; i + 1 < k; ++i) d1(i, i) = -1, d1(i, i + 1) = 1;
    const Eigen::MatrixXd slope = d1.transpose() * d1;
    prior += prior.trace() / slope.trace() * slope;
  }
  hessian_ = data + smoothness * data.trace() / prior.trace() * prior;
  factor_.compute(hessian_);
  operator_ = factor_.solve(sensitivity_.transpose());
  prior_pull_ = Eigen::VectorXd::Zero(k);
}

void SpectralReconstruction::use_pca_prior(const Eigen::MatrixXd& training, std::size_t components, double weight) {
  const Eigen::Index k = static_cast<Eigen::Index>(grid_.count);
  if (training.rows() != k || training.cols() < 2)
    throw InputError("spectral reconstruction: the PCA training set needs at least 2 spectra on the grid of " + std::to_string(grid_.count));
  if (components < 1 || components >= static_cast<std::size_t>(training.cols()))
    throw InputError("spectral reconstruction: " + std::to_string(components) + " PCA components from " + std::to_string(training.cols()) +
                     " training spectra; use 1.." + std::to_string(training.cols() - 1));
  if (!training.allFinite() || !(weight > 0)) throw InputError("spectral reconstruction: the PCA prior needs finite spectra and a positive weight");
  const Eigen::VectorXd mean = training.rowwise().mean();
  const Eigen::MatrixXd centred = training.colwise() - mean;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinU);
  const Eigen::MatrixXd basis = svd.matrixU().leftCols(static_cast<Eigen::Index>(components));
  const Eigen::MatrixXd outside = Eigen::MatrixXd::Identity(k, k) - basis * basis.transpose();  // I − P
  const Eigen::MatrixXd data = sensitivity_.transpose() * sensitivity_;
  const double nu = weight * data.trace() / outside.trace();
  hessian_ += nu * outside;
  prior_pull_ = nu * outside * mean;
  factor_.compute(hessian_);
  operator_ = factor_.solve(sensitivity_.transpose());
}

Eigen::VectorXd SpectralReconstruction::reconstruct(const Eigen::VectorXd& bands) const {
  if (bands.size() != sensitivity_.rows())
    throw InputError("spectral reconstruction: " + std::to_string(bands.size()) + " band values for " + std::to_string(sensitivity_.rows()) + " bands");
  if (!bands.allFinite()) throw InputError("spectral reconstruction: a band value is not finite");
  const Eigen::VectorXd g = sensitivity_.transpose() * bands + prior_pull_;
  Eigen::VectorXd r = factor_.solve(g).cwiseMax(0.0).cwiseMin(1.0);
  // Coordinate descent on ½ rᵀHr − gᵀr within the box: each step is exact for its coordinate,
  // so the objective falls monotonically to the constrained minimum (H is positive definite).
  Eigen::VectorXd hr = hessian_ * r;
  for (int sweep = 0; sweep < 500; ++sweep) {
    double change = 0;
    for (Eigen::Index k = 0; k < r.size(); ++k) {
      const double updated = std::clamp(r(k) + (g(k) - hr(k)) / hessian_(k, k), 0.0, 1.0), delta = updated - r(k);
      if (delta == 0) continue;
      hr += delta * hessian_.col(k);
      r(k) = updated;
      change = std::max(change, std::abs(delta));
    }
    if (change < 1e-10) break;
  }
  return r;
}

Eigen::VectorXd SpectralReconstruction::expected_error(const Eigen::VectorXd& band_sigma) const {
  if (band_sigma.size() != sensitivity_.rows()) throw InputError("spectral reconstruction: one σ per band");
  const Eigen::MatrixXd scaled = operator_ * band_sigma.asDiagonal();
  return scaled.rowwise().norm();
}

}  // namespace spax
