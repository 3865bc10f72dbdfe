#include "render/material/svbrdf_ward.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "spectral/error.hpp"

namespace spax {

SvbrdfWard::SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel)
    : LambertLobeMaps(width, height, grid),
      alpha_x(width * height, 0.1f),
      alpha_y(width * height, 0.1f),
      phi(width * height, 0.f),
      f0(width * height, 0.04f),
      variant_(variant),
      fresnel_(fresnel) {}

SvbrdfWard::SvbrdfWard(std::size_t width, std::size_t height, WavelengthGrid grid, WardVariant variant, bool fresnel, Maps maps)
    : LambertLobeMaps(width, height, grid, std::move(maps.kd), std::move(maps.ks), std::move(maps.normal)),
      alpha_x(std::move(maps.alpha_x)),
      alpha_y(std::move(maps.alpha_y)),
      phi(std::move(maps.phi)),
      f0(std::move(maps.f0)),
      variant_(variant),
      fresnel_(fresnel) {
  const std::size_t n = width * height;
  if (alpha_x.size() != n || alpha_y.size() != n || phi.size() != n || f0.size() != n)
    throw std::invalid_argument("SvbrdfWard: maps do not match " + std::to_string(width) + "x" + std::to_string(height));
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
  for (std::size_t t = 0; t < width_ * height_; ++t) {
    if (!(alpha_x[t] > 0 && std::isfinite(alpha_x[t]))) fail("SVBRDF", "alpha_x", t, alpha_x[t], "must be a positive finite roughness");
    if (!(alpha_y[t] > 0 && std::isfinite(alpha_y[t]))) fail("SVBRDF", "alpha_y", t, alpha_y[t], "must be a positive finite roughness");
    if (!std::isfinite(phi[t])) fail("SVBRDF", "phi", t, phi[t], "must be finite");
    if (!(f0[t] >= 0 && f0[t] <= 1)) fail("SVBRDF", "f0", t, f0[t], "must lie in [0, 1]");
  }
  validate_common("SVBRDF", false);
}

}  // namespace spax
