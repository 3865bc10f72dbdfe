// Synthetic texels for the fit's tests and benchmark: a known Lambert + Ward texel observed
// from random directions (half of the light directions drawn from the lobe, so the highlight
// is seen), with relative Gaussian noise.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/ward_texel_fit.hpp"

namespace spax {

struct SyntheticTexel {
  WardShape shape;
  std::vector<double> kd, ks;  // per band
};

// `count` samples spread evenly over the texel's bands; value = model × (1 + noise · N(0, 1)),
// weight = 1 / (noise · model + 1e-4)².
std::vector<Sample> synthetic_samples(const SyntheticTexel& texel, const WardFitSettings& model, std::size_t count, double noise,
                                      std::mt19937_64& rng);

// A random texel: normal within 25° of +z, αx, αy in [0.04, 0.4], φ any, kd in [0.05, 0.8],
// ks in [0.2, 1], F0 in [0.02, 0.9].
SyntheticTexel random_texel(std::size_t bands, std::mt19937_64& rng);

}  // namespace spax
