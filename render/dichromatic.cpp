#include "render/dichromatic.hpp"

#include <cmath>
#include <string>

#include "render/blinn_phong.hpp"
#include "spectral/error.hpp"

namespace spax {

DichromaticBlinnPhong::DichromaticBlinnPhong(std::size_t width, std::size_t height, WavelengthGrid grid)
    : kd(width * height * grid.count, 0.f),
      ks(width * height * grid.count, 0.f),
      exponent(width * height, 1.f),
      normal(width * height, Eigen::Vector3f(0, 0, 1)),
      width_(width),
      height_(height),
      grid_(grid) {}

std::span<const float> DichromaticBlinnPhong::basis(std::size_t x, std::size_t y, std::size_t j) const {
  const BigBuffer<float>& map = j == 0 ? kd : ks;
  return std::span<const float>(map).subspan(index(x, y) * grid_.count, grid_.count);
}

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
  const std::size_t n = width_ * height_, bands = grid_.count;
  auto fail = [&](const char* map, std::size_t t, double value, const char* rule) {
    throw InputError("dichromatic map '" + std::string(map) + "' at texel (" + std::to_string(t % width_) + ", " + std::to_string(t / width_) +
                     "): " + std::to_string(value) + " " + rule);
  };
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t k = 0; k < bands; ++k) {
      if (!(std::isfinite(kd[t * bands + k]) && kd[t * bands + k] >= 0)) fail("kd", t, kd[t * bands + k], "must be finite and >= 0");
      if (!(std::isfinite(ks[t * bands + k]) && ks[t * bands + k] >= 0)) fail("ks", t, ks[t * bands + k], "must be finite and >= 0");
    }
    if (!(std::isfinite(exponent[t]) && exponent[t] >= 0 && exponent[t] <= 1e6)) fail("exponent", t, exponent[t], "must be in [0, 1e6]");
    if (!(normal[t].allFinite() && normal[t].z() > 0)) fail("normal", t, normal[t].z(), "must be finite, facing up");
  }
}

}  // namespace spax
