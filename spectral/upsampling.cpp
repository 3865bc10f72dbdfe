#include "spectral/upsampling.hpp"

#include <Eigen/LU>
#include <cmath>
#include <vector>

namespace spax {

Spectrum SigmoidPolynomial::to_spectrum(const WavelengthGrid& grid) const {
  std::vector<double> v(grid.count);
  for (std::size_t k = 0; k < grid.count; ++k) v[k] = (*this)(grid[k]);
  return {grid, std::move(v)};
}

// Levenberg–Marquardt on rgb(c) − target = 0; returns whether it reached the tolerance.
bool RgbUpsampler::solve(const Eigen::Vector3d& target, Eigen::Vector3d& c, double tolerance) const {
  const WavelengthGrid& grid = to_rgb_.grid;
  auto evaluate = [&](const Eigen::Vector3d& coeff, Eigen::Vector3d& f, Eigen::Matrix3d* jacobian) {
    f = -target;
    if (jacobian) jacobian->setZero();
    for (std::size_t k = 0; k < grid.count; ++k) {
      const double t = SigmoidPolynomial::t_of(grid[k]);
      const double x = (coeff[0] * t + coeff[1]) * t + coeff[2];
      const Eigen::Vector3d w(to_rgb_.r[k], to_rgb_.g[k], to_rgb_.b[k]);
      f += SigmoidPolynomial::sigmoid(x) * w;
      if (jacobian) {
        const double ds = 0.5 / std::pow(1.0 + x * x, 1.5);
        *jacobian += (ds * w) * Eigen::RowVector3d(t * t, t, 1.0);
      }
    }
  };
  Eigen::Vector3d f;
  Eigen::Matrix3d J;
  evaluate(c, f, &J);
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if (f.cwiseAbs().maxCoeff() < tolerance) return true;
    const Eigen::Matrix3d JtJ = J.transpose() * J;
    Eigen::Matrix3d A = JtJ;
    A.diagonal() += lambda * JtJ.diagonal() + Eigen::Vector3d::Constant(1e-15);
    const Eigen::Vector3d step = -A.partialPivLu().solve(J.transpose() * f);
    Eigen::Vector3d f_new;
    evaluate(c + step, f_new, nullptr);
    if (f_new.squaredNorm() < f.squaredNorm()) {
      c += step;
      lambda = std::max(lambda * 0.3, 1e-12);
      evaluate(c, f, &J);
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) return false;
    }
  }
  return f.cwiseAbs().maxCoeff() < tolerance;
}

UpsamplingFit RgbUpsampler::fit(const Eigen::Vector3d& target) const {
  const Eigen::Vector3d grey = Eigen::Vector3d::Constant(0.5);  // c = 0 gives ρ = ½ exactly
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  // Walk from grey to the target; halve the step whenever a stage fails to converge.
  double done = 0.0, step = 0.25;
  while (done < 1.0 && step > 1e-4) {
    const double next = std::min(1.0, done + step);
    Eigen::Vector3d trial = c;
    if (solve(grey + next * (target - grey), trial, next >= 1.0 ? 1e-12 : 1e-8)) {
      c = trial;
      done = next;
      step = std::min(step * 2.0, 0.5);
    } else {
      step *= 0.5;
    }
  }
  if (done < 1.0) solve(target, c, 1e-12);  // best effort; the residual says how close it got
  SigmoidPolynomial s{c};
  const Eigen::Vector3d reached = to_rgb_.rgb(s.to_spectrum(to_rgb_.grid).values());
  return {s, reached, (reached - target).cwiseAbs().maxCoeff()};
}

}  // namespace spax
