#include "render/brdf/blinn_phong.hpp"

#include <cmath>

namespace spax {

double BlinnPhongLobe::eval(const Vec3& i, const Vec3& o) const {
  if (i.z() <= 0 || o.z() <= 0) return 0;
  return std::pow((i + o).normalized().z(), exponent);
}

bool BlinnPhongLobe::sample(const Vec3& i, double u1, double u2, Vec3& o) const {
  const double cos_theta = std::pow(u1, 1.0 / (exponent + 1.0));
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * M_PI * u2;
  const Vec3 h(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
  o = 2.0 * i.dot(h) * h - i;
  return o.z() > 0 && i.dot(h) > 0;
}

double BlinnPhongLobe::pdf(const Vec3& i, const Vec3& o) const {
  const Vec3 hp = i + o;
  if (hp.squaredNorm() == 0) return 0;
  const Vec3 h = hp.normalized();
  const double hi = h.dot(i);
  if (h.z() <= 0 || hi <= 0) return 0;
  return (exponent + 1.0) / (2.0 * M_PI) * std::pow(h.z(), exponent) / (4.0 * hi);
}

}  // namespace spax
