// The SVBRDF fit over a sample store: photometric-stereo normals from the white band, k-means
// clusters on diffuse colour and specular response, a lobe seed per cluster, then the per-texel
// Ward fit (fit/ward_texel_fit.hpp) from that seed, with failed texels flagged and filled from
// their cluster. Parallel over texels; every texel's result depends only on its own samples and
// its cluster's seed, so it is the same for any thread count.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "fit/sample_store.hpp"
#include "fit/texel_clustering.hpp"
#include "fit/ward_texel_fit.hpp"

namespace spax {

enum TexelFitFlag : std::uint8_t {
  kTexelFitted = 0,
  kTexelFilled = 1,  // its own fit failed (diverged, off its normal, residual far above its cluster's): the cluster's lobe
  kTexelUnseen = 2,  // too few samples (never lit or never seen): the cluster's lobe, or nothing
};

struct ClusterSeed {
  WardShape shape;         // normal (0, 0, 1); φ as a turn of the reference tangent
  double phi = 0;
  std::vector<double> ks;  // per band: the median of the seeding fits (the ks prior of its texels)
  double rel_rms = 0;      // median relative residual of its texels (set after the per-texel fit)
  bool anisotropic = false;
};

struct SvbrdfFitOptions {
  WardFitSettings ward;
  std::size_t clusters = 8;
  std::size_t seed_texels = 24;   // per cluster, fitted from generic starts to seed it
  std::size_t min_samples = 12;   // fewer: the texel is unseen
  double prior_weight = 0.3;      // the pull of ln α and ks toward the cluster (see WardFitSettings)
  double f0_prior_weight = 0.1;   // of logit F0: weaker, F0 of a metal shows only in how its highlights grow with angle
};

struct SvbrdfFitResult {
  std::size_t width = 0, height = 0, bands = 0;
  std::vector<WardShape> shape;      // per texel, holder frame
  std::vector<float> kd, ks;         // per texel × band
  std::vector<float> rel_rms;        // per texel, RMS relative residual of its samples
  std::vector<std::uint16_t> iterations;
  std::vector<std::uint8_t> flag;    // TexelFitFlag
  std::vector<std::int32_t> cluster; // −1: none
  std::vector<ClusterSeed> seeds;
};

// progress(done, total) is called from the calling thread only, between batches of texels.
SvbrdfFitResult fit_svbrdf(const SampleStore& store, const SvbrdfFitOptions& options,
                           const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace spax
