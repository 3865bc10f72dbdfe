// The dichromatic (Blinn-Phong) backend's fit, per texel and band (REFERENCE.md §1): the
// cosine-normalised responses against kd + π Ks (n·h)^Ke, with kd and Ks in closed form for each
// Ke (variable projection) and Ke by a one-dimensional search. Fast: no Jacobians, no Ceres.
#pragma once
#include <cstdint>
#include <vector>

#include "fit/svbrdf/photometric_stereo.hpp"
#include "fit/samples/sample_store.hpp"

namespace spax {

struct DichromaticFit {
  // Per texel: kd (reflectance), Ks and Ke of f = kd/π + Ks (n·h)^Ke; solved = 0 where there
  // were too few samples (kd alone when there was no highlight: ks = 0, ke = 0).
  std::vector<float> kd, ks, ke;
  std::vector<std::uint8_t> solved;
};

// Responses r = value / cos θi = π f of one band's samples, at the photometric normal; samples
// beyond 87° from it (light or view) are dropped. Ke on a log grid 1..10⁴ refined by golden
// section; kd, Ks ≥ 0 by least squares for each. A texel whose lobe peak is under `threshold`
// of its brightest response is Lambertian (ks = ke = 0).
// With `exponent` (one Ke per texel, e.g. another band's), only kd and Ks are solved, at that Ke
// (Ke = 0: Lambertian).
DichromaticFit fit_dichromatic(const SampleStore& store, const PhotometricNormals& normals, std::uint16_t band, double threshold = 0.05,
                               const std::vector<float>* exponent = nullptr);

}  // namespace spax
