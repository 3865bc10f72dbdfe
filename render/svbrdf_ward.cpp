#include "render/svbrdf_ward.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "spectral/error.hpp"

namespace spax {

SvbrdfWard::SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel)
    : kd(width * height * grid.count, 0.f),
      ks(width * height * grid.count, 0.f),
      alpha_x(width * height, 0.1f),
      alpha_y(width * height, 0.1f),
      phi(width * height, 0.f),
      f0(width * height, 0.04f),
      normal(width * height, Eigen::Vector3f(0, 0, 1)),
      width_(width),
      height_(height),
      grid_(grid),
      variant_(variant),
      fresnel_(fresnel) {}

SvbrdfWard::SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel, Maps maps)
    : kd(std::move(maps.kd)),
      ks(std::move(maps.ks)),
      alpha_x(std::move(maps.alpha_x)),
      alpha_y(std::move(maps.alpha_y)),
      phi(std::move(maps.phi)),
      f0(std::move(maps.f0)),
      normal(std::move(maps.normal)),
      width_(width),
      height_(height),
      grid_(grid),
      variant_(variant),
      fresnel_(fresnel) {
  const std::size_t n = width * height;
  if (kd.size() != n * grid.count || ks.size() != n * grid.count || alpha_x.size() != n || alpha_y.size() != n || phi.size() != n ||
      f0.size() != n || normal.size() != n)
    throw std::invalid_argument("SvbrdfWard: maps do not match " + std::to_string(width) + "x" + std::to_string(height));
}

std::span<const float> SvbrdfWard::basis(std::size_t x, std::size_t y, std::size_t j) const {
  const BigBuffer<float>& map = j == 0 ? kd : ks;
  return std::span<const float>(map).subspan(index(x, y) * grid_.count, grid_.count);
}

void SvbrdfWard::weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const {
  const std::size_t t = index(x, y);
  const Eigen::Vector3f& nf = normal[t];
  // Shading frame: the texel's normal in the surface frame, tangent turned by φ.
  const LocalFrame frame = LocalFrame::from_normal(Vec3(nf.x(), nf.y(), nf.z())).rotated(phi[t]);
  const Vec3 i = frame.to_local(wi), o = frame.to_local(wo);
  if (i.z() <= 0 || o.z() <= 0) {
    c[0] = c[1] = 0;
    return;
  }
  c[0] = 1.0 / M_PI;
  const WardLobe lobe{alpha_x[t], alpha_y[t], variant_};
  double specular = lobe.eval(i, o);
  if (fresnel_ && specular > 0) specular *= schlick_fresnel(f0[t], i.dot((i + o).normalized()));
  c[1] = specular;
}

void SvbrdfWard::validate() const {
  auto fail = [&](const char* map, std::size_t t, double value, const char* rule) {
    throw InputError("SVBRDF map '" + std::string(map) + "' at texel (" + std::to_string(t % width_) + ", " +
                     std::to_string(t / width_) + "): " + format_number(value) + " " + rule);
  };
  for (std::size_t t = 0; t < width_ * height_; ++t) {
    if (!(alpha_x[t] > 0 && std::isfinite(alpha_x[t]))) fail("alpha_x", t, alpha_x[t], "must be a positive finite roughness");
    if (!(alpha_y[t] > 0 && std::isfinite(alpha_y[t]))) fail("alpha_y", t, alpha_y[t], "must be a positive finite roughness");
    if (!std::isfinite(phi[t])) fail("phi", t, phi[t], "must be finite");
    if (!(f0[t] >= 0 && f0[t] <= 1)) fail("f0", t, f0[t], "must lie in [0, 1]");
    if (!(normal[t].allFinite() && normal[t].z() > 0)) fail("normal", t, normal[t].z(), "must be finite, facing up");
    for (std::size_t k = 0; k < grid_.count; ++k) {
      if (!std::isfinite(kd[t * grid_.count + k])) fail("kd", t, kd[t * grid_.count + k], "must be finite");
      if (!std::isfinite(ks[t * grid_.count + k])) fail("ks", t, ks[t * grid_.count + k], "must be finite");
    }
  }
}

}  // namespace spax
