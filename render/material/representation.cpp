#include "render/material/representation.hpp"

#include <algorithm>
#include <vector>

namespace spax {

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
