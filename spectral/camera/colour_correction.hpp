// Colour calibration with a chart: the linear map from a camera's band values (N filter bands,
// or RGB) to CIE XYZ that best reproduces the chart's reference, and its ΔE00 per patch.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spax {

struct ColourCorrection {
  Eigen::MatrixXd matrix;           // 3 × N: XYZ (perfect white Y = 100) = matrix · bands
  std::vector<double> delta_e;      // ΔE00 per patch of the fitted matrix
  std::vector<double> delta_e_held_out;  // ΔE00 per patch with the matrix fitted to the other patches
  double mean() const;
  double mean_held_out() const;
  double max() const;
};

// bands: patches × N band values (reflectance factors); reference: patches × 3 XYZ (Y = 100 for
// the perfect white); white: the reference white's XYZ for L*a*b*. Least squares in XYZ,
// weighted by 1 / (Y + 1) so dark patches count in proportion to how visible their errors are.
// InputError for fewer patches than unknowns per row (N + 1) or non-finite input.
ColourCorrection fit_colour_correction(const Eigen::MatrixXd& bands, const Eigen::MatrixXd& reference, const Eigen::Vector3d& white);

}  // namespace spax
