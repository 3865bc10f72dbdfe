#include "render/representation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spax {

void Representation::weights_at(double u, double v, const Vec3& wi, const Vec3& wo, std::span<double> c) const {
  const auto nearest = [](double p, std::size_t n) { return std::min<std::size_t>(static_cast<std::size_t>(std::lround(std::max(p, 0.0))), n - 1); };
  weights(nearest(u, width()), nearest(v, height()), wi, wo, c);
}

void Representation::eval(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> out) const {
  std::vector<double> c(basis_count());
  weights(x, y, wi, wo, c);
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t j = 0; j < c.size(); ++j) {
    const std::span<const float> b = basis(x, y, j);
    for (std::size_t k = 0; k < out.size(); ++k) out[k] += c[j] * b[k];
  }
}

}  // namespace spax
