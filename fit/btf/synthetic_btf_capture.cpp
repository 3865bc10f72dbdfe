#include "fit/btf/synthetic_btf_capture.hpp"

#include <cmath>

#include "render/brdf/local_frame.hpp"

namespace spax {

double SyntheticBtfCapture::value(std::size_t t, std::size_t band, const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) const {
  const SyntheticTexel& x = texels[t];
  return ward_model_value(x.shape, x.kd[band], x.ks[band], model, wi, wo);
}

SyntheticBtfCapture synthetic_btf_capture(std::size_t width, std::size_t height, std::size_t filter_bands, std::uint64_t seed) {
  SyntheticBtfCapture c;
  c.model.fresnel = true;
  std::mt19937_64 rng(seed);
  const std::size_t bands = 1 + filter_bands;
  std::vector<SyntheticTexel> materials;
  for (int m = 0; m < 4; ++m) materials.push_back(random_texel(bands, rng));
  std::vector<Vec3> views, white, colour;
  for (double azimuth : {0.0, M_PI})
    for (double inclination : {5.0, 22.5, 45.0, 67.5}) views.push_back(spherical_direction(inclination * M_PI / 180, azimuth));
  const double golden = M_PI * (3.0 - std::sqrt(5.0)), z0 = std::cos(10 * M_PI / 180), z1 = std::cos(75 * M_PI / 180);
  for (int k = 0; k < 30; ++k) white.push_back(spherical_direction(std::acos(z0 - (z0 - z1) * (k + 0.5) / 30), golden * k));
  for (int k = 0; k < 4; ++k) colour.push_back(spherical_direction(M_PI / 4, (45.0 + 90.0 * k) * M_PI / 180));

  SampleStore& s = c.store;
  s.width = width, s.height = height;
  s.bands.push_back({"white", "", 550});
  for (std::size_t b = 0; b < filter_bands; ++b) s.bands.push_back({"colour", "f" + std::to_string(b), 400 + 300.0 * b / std::max<std::size_t>(1, filter_bands - 1)});
  s.offsets.push_back(0);
  std::uniform_real_distribution<double> uniform(0, 1);
  for (std::size_t t = 0; t < width * height; ++t) {
    // Materials in blocks of 8 × 8 texels, each texel with its own tilt and a ±10 % albedo change.
    SyntheticTexel x = materials[((t % width) / 8 + (t / width) / 8) % materials.size()];
    const double tilt = 20 * M_PI / 180 * std::sqrt(uniform(rng)), azimuth = 2 * M_PI * uniform(rng);
    x.shape.frame = ward_frame(spherical_direction(tilt, azimuth), 0.3);
    const double albedo = 0.9 + 0.2 * uniform(rng);
    for (double& kd : x.kd) kd *= albedo;
    c.texels.push_back(x);
    auto add = [&](const Vec3& wi, const Vec3& wo, std::uint16_t band) {
      const double v = ward_model_value(x.shape, x.kd[band], x.ks[band], c.model, wi, wo);
      s.samples.push_back({wi.cast<float>(), wo.cast<float>(), static_cast<float>(v), 1.0f, band});
    };
    for (const Vec3& wo : views) {
      for (const Vec3& wi : white) add(wi, wo, 0);
      for (std::size_t b = 1; b < bands; ++b)
        for (const Vec3& wi : colour) add(wi, wo, static_cast<std::uint16_t>(b));
    }
    s.offsets.push_back(s.samples.size());
  }
  return c;
}

}  // namespace spax
