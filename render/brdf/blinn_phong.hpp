// The Blinn-Phong lobe of the dichromatic backend: f_s = Ks (n·h)^Ke as a cosine-normalised
// response (radiance / (irradiance · cosθi)), with importance sampling of (n·h)^Ke.
#pragma once
#include "render/brdf/local_frame.hpp"

namespace spax {

struct BlinnPhongLobe {
  double exponent;  // Ke

  // (n·h)^Ke for i, o in the local frame; 0 below the horizon. Multiply by Ks.
  double eval(const Vec3& i, const Vec3& o) const;
  // h with density (Ke + 1)/(2π) (n·h)^Ke, reflected about it; false below the horizon.
  bool sample(const Vec3& i, double u1, double u2, Vec3& o) const;
  double pdf(const Vec3& i, const Vec3& o) const;
};

// Lambert: f = 1/π (multiply by kd); sampling is cosine-weighted, pdf = cosθo/π.
inline double lambert_pdf(const Vec3& o) { return o.z() > 0 ? o.z() / M_PI : 0.0; }

}  // namespace spax
