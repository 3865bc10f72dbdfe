#include "spectral/camera/colour_correction.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>

#include "spectral/color_spaces.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

Eigen::MatrixXd solve(const Eigen::MatrixXd& bands, const Eigen::MatrixXd& reference, const std::vector<bool>& use) {
  const Eigen::Index n = bands.cols();
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n), rhs = Eigen::MatrixXd::Zero(n, 3);
  for (Eigen::Index i = 0; i < bands.rows(); ++i) {
    if (!use[static_cast<std::size_t>(i)]) continue;
    const double w = 1.0 / (reference(i, 1) + 1.0);
    normal += w * bands.row(i).transpose() * bands.row(i);
    rhs += w * bands.row(i).transpose() * reference.row(i);
  }
  return normal.ldlt().solve(rhs).transpose();  // 3 × N
}

double delta_e_of(const Eigen::MatrixXd& m, const Eigen::VectorXd& b, const Eigen::Vector3d& xyz, const Eigen::Vector3d& white) {
  const Eigen::Vector3d predicted = m * b;
  return delta_e_2000(xyz_to_lab(xyz, white), xyz_to_lab(predicted, white));
}

}  // namespace

double ColourCorrection::mean() const { return std::accumulate(delta_e.begin(), delta_e.end(), 0.0) / static_cast<double>(delta_e.size()); }
double ColourCorrection::mean_held_out() const {
  return std::accumulate(delta_e_held_out.begin(), delta_e_held_out.end(), 0.0) / static_cast<double>(delta_e_held_out.size());
}
double ColourCorrection::max() const { return *std::max_element(delta_e.begin(), delta_e.end()); }

ColourCorrection fit_colour_correction(const Eigen::MatrixXd& bands, const Eigen::MatrixXd& reference, const Eigen::Vector3d& white) {
  if (bands.rows() != reference.rows() || reference.cols() != 3)
    throw InputError("colour calibration: " + std::to_string(bands.rows()) + " measured patches but " + std::to_string(reference.rows()) + " references");
  if (bands.rows() < bands.cols() + 2)
    throw InputError("colour calibration: " + std::to_string(bands.rows()) + " patches cannot fix a matrix on " + std::to_string(bands.cols()) +
                     " bands; give at least " + std::to_string(bands.cols() + 2));
  if (!bands.allFinite() || !reference.allFinite()) throw InputError("colour calibration: a value is not a finite number");
  const std::size_t count = static_cast<std::size_t>(bands.rows());
  ColourCorrection out;
  std::vector<bool> all(count, true);
  out.matrix = solve(bands, reference, all);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Index r = static_cast<Eigen::Index>(i);
    out.delta_e.push_back(delta_e_of(out.matrix, bands.row(r).transpose(), reference.row(r).transpose(), white));
    std::vector<bool> others(count, true);
    others[i] = false;
    out.delta_e_held_out.push_back(delta_e_of(solve(bands, reference, others), bands.row(r).transpose(), reference.row(r).transpose(), white));
  }
  return out;
}

}  // namespace spax
