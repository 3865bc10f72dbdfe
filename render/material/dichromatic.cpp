#include "render/material/dichromatic.hpp"

#include <cmath>
#include <string>

#include "render/brdf/blinn_phong.hpp"
#include "spectral/error.hpp"

namespace spax {

DichromaticBlinnPhong::DichromaticBlinnPhong(std::size_t width, std::size_t height, WavelengthGrid grid)
    : LambertLobeMaps(width, height, grid), exponent(width * height, 1.f) {}

void DichromaticBlinnPhong::weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const {
  const std::size_t t = index(x, y);
  const Eigen::Vector3f& nf = normal[t];
  const LocalFrame frame = LocalFrame::from_normal(Vec3(nf.x(), nf.y(), nf.z()));
  const Vec3 i = frame.to_local(wi), o = frame.to_local(wo);
  if (i.z() <= 0 || o.z() <= 0) {
    c[0] = c[1] = 0;
    return;
  }
  c[0] = 1.0 / M_PI;
  c[1] = BlinnPhongLobe{exponent[t]}.eval(i, o);
}

void DichromaticBlinnPhong::validate() const {
  for (std::size_t t = 0; t < width_ * height_; ++t)
    if (!(std::isfinite(exponent[t]) && exponent[t] >= 0 && exponent[t] <= 1e6)) fail("dichromatic", "exponent", t, exponent[t], "must be in [0, 1e6]");
  validate_common("dichromatic", true);
}

}  // namespace spax
