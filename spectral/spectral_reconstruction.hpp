// Spectral reconstruction from N filter bands to a wavelength grid: regularised least squares
// (second-difference smoothness prior) with 0 ≤ r ≤ 1 bounds, and the error it expects.
#pragma once
#include <vector>

#include <Eigen/Core>
#include <Eigen/Cholesky>

#include "spectral/wavelength_grid.hpp"

namespace spax {

class SpectralReconstruction {
public:
  // sensitivity: one row per band on `grid` (LED SPD × filter × QE × Δλ, any scale); each row is
  // normalised so a perfect white diffuser reads 1 in every band (reflectance factors).
  // smoothness: weight of ‖D² r‖² relative to the data term, per unit trace.
  SpectralReconstruction(const WavelengthGrid& grid, const Eigen::MatrixXd& sensitivity, double smoothness = 1e-3);

  // Optional PCA prior: `training` holds reflectances on the grid, one per column; the first
  // `components` principal directions about their mean span a subspace, and ‖(I − P)(r − mean)‖²
  // (the distance from it), weighted by `weight` per unit trace, joins the smoothness term. The
  // problem stays a box-constrained quadratic, so the bounds still hold exactly.
  void use_pca_prior(const Eigen::MatrixXd& training, std::size_t components, double weight = 1.0);

  // The reflectance on the grid best explaining the band reflectance factors, within [0, 1]
  // (the bound-constrained problem is solved exactly by projected coordinate descent).
  Eigen::VectorXd reconstruct(const Eigen::VectorXd& bands) const;
  // Band values a reflectance would give (the forward model).
  Eigen::VectorXd bands_of(const Eigen::VectorXd& reflectance) const { return sensitivity_ * reflectance; }

  // Standard deviation per wavelength of the (unconstrained) reconstruction from band noise of
  // the given σ per band: diag(R Σ Rᵀ)^½ with R the linear reconstruction operator.
  Eigen::VectorXd expected_error(const Eigen::VectorXd& band_sigma) const;

  // The unconstrained reconstruction as a matrix (grid × bands): its columns are spectra whose
  // combination by the band values is the reconstruction without bounds or PCA pull.
  const Eigen::MatrixXd& linear_operator() const { return operator_; }

  const WavelengthGrid& grid() const { return grid_; }
  std::size_t bands() const { return static_cast<std::size_t>(sensitivity_.rows()); }

private:
  WavelengthGrid grid_;
  Eigen::MatrixXd sensitivity_;  // normalised rows
  Eigen::MatrixXd hessian_;      // AᵀA + μ DᵀD (+ ν (I − P))
  Eigen::MatrixXd operator_;     // H⁻¹ Aᵀ
  Eigen::VectorXd prior_pull_;   // ν (I − P) mean: the PCA prior's linear term (zero without one)
  Eigen::LDLT<Eigen::MatrixXd> factor_;  // of hessian_, for the unconstrained start
};

}  // namespace spax
