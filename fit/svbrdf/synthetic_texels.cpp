#include "fit/svbrdf/synthetic_texels.hpp"

#include <cmath>

#include "render/brdf/local_frame.hpp"

namespace spax {

std::vector<Sample> synthetic_samples(const SyntheticTexel& texel, const WardFitSettings& model, std::size_t count, double noise,
                                      std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  const Eigen::Matrix3d& frame = texel.shape.frame;
  const WardLobe lobe{texel.shape.alpha_x, texel.shape.alpha_y, model.variant};
  std::vector<Sample> out;
  while (out.size() < count) {
    // View within 70° of the normal; light from the lobe or from the cosine hemisphere.
    Vec3 o = sample_cosine_hemisphere(uniform(rng), uniform(rng));
    if (o.z() < std::cos(70 * M_PI / 180)) continue;
    Vec3 i;
    if (out.size() % 2 == 0) {
      if (!lobe.sample(o, uniform(rng), uniform(rng), i)) continue;
    } else {
      i = sample_cosine_hemisphere(uniform(rng), uniform(rng));
    }
    if (i.z() < 0.1 || o.z() < 0.1) continue;
    const Eigen::Vector3d wi = frame * i, wo = frame * o;
    const std::size_t band = out.size() % texel.kd.size();
    const double value = ward_model_value(texel.shape, texel.kd[band], texel.ks[band], model, wi, wo);
    const double sigma = noise * value + 1e-4;
    out.push_back({wi.cast<float>(), wo.cast<float>(), static_cast<float>(value * (1 + noise * gauss(rng))), static_cast<float>(1 / (sigma * sigma)),
                   static_cast<std::uint16_t>(band)});
  }
  return out;
}

SyntheticTexel random_texel(std::size_t bands, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0, 1);
  SyntheticTexel t;
  const double tilt = 25 * M_PI / 180 * std::sqrt(uniform(rng)), azimuth = 2 * M_PI * uniform(rng);
  t.shape.frame = ward_frame(spherical_direction(tilt, azimuth), M_PI * (uniform(rng) - 0.5));
  t.shape.alpha_x = 0.04 + 0.36 * uniform(rng), t.shape.alpha_y = 0.04 + 0.36 * uniform(rng);
  if (t.shape.alpha_x > t.shape.alpha_y) std::swap(t.shape.alpha_x, t.shape.alpha_y);
  t.shape.f0 = 0.02 + 0.88 * uniform(rng);
  for (std::size_t b = 0; b < bands; ++b) t.kd.push_back(0.05 + 0.75 * uniform(rng)), t.ks.push_back(0.2 + 0.8 * uniform(rng));
  return t;
}

}  // namespace spax
