// The SVBRDF fit over a sample store: photometric-stereo normals from the white band, k-means
// clusters on diffuse colour and specular response, one or two lobe seeds per cluster, then the
// per-texel Ward fit (fit/svbrdf/ward_texel_fit.hpp) from the seed that fits it best, with
// empirical-Bayes priors toward that seed, failed texels flagged and filled from it. Parallel
// over texels; every texel's result depends only on its own samples and its cluster's seeds, so
// it is the same for any thread count.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "fit/share/rank_share.hpp"
#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/texel_clustering.hpp"
#include "fit/svbrdf/ward_texel_fit.hpp"

namespace spax {

enum TexelFitFlag : std::uint8_t {
  kTexelFitted = 0,
  kTexelFilled = 1,  // its own fit failed (diverged, off its normal, residual far above its cluster's): its seed's lobe or a fitted neighbour's, whichever explains its samples better
  kTexelUnseen = 2,  // too few samples (never lit or seen, or every pixel seeing it reaches past the raster's edge): the nearest texel's values
  kTexelOutside = 3, // not part of the object (outside a single view's mask): black, not filled
  kTexelSpatialOutlier = 4,  // fitted, but agrees with none of its neighbours (fit/svbrdf/spatial_outliers.hpp)
};

// A lobe that seeds and pulls the texels of a k-means cluster; a cluster has one or two (when
// its seeding fits fall into two lobe groups), and each texel keeps the one that fits it best.
struct ClusterSeed {
  std::size_t cluster = 0;  // the k-means cluster it seeds
  WardShape shape;         // normal (0, 0, 1); φ as a turn of the reference tangent
  double phi = 0;
  std::vector<double> ks;  // per band: the median of the seeding fits (the ks prior of its texels)
  double rel_rms = 0;      // median relative residual of its seeding fits
  bool anisotropic = false;
  // Robust standard deviations of its seeding fits' ln α (αx and αy pooled), ks (bands pooled)
  // and logit F0: how much the material varies, which sets how hard it pulls its texels.
  double alpha_spread = 0, ks_spread = 0, f0_spread = 0;
  // The lobe its seeding fits support (the most common choice of their better half, each by
  // held-out prediction): a texel of the cluster takes another only on strong evidence of its own.
  LobeColour lobe = LobeColour::coloured;
};

struct SvbrdfFitOptions {
  WardFitSettings ward;
  std::size_t clusters = 8;
  std::size_t seed_texels = 24;   // per cluster, fitted from generic starts to seed it
  std::size_t min_samples = 12;   // fewer: the texel is unseen
  // The priors toward the seed are empirical Bayes: each weight is the seed's typical residual
  // over the spread of its seeding fits in that parameter (a uniform material pulls hard, a
  // varied one lets its texels go), times this.
  double prior_scale = 1.0;
  // Two estimates of one normal, combined as Bayes would: each texel's normal is pulled toward
  // its photometric-stereo normal with weight (its seed's typical residual) / (photometric
  // stereo's standard error there), so the lobe moves it only as far as its own evidence
  // outweighs the diffuse's. For single-view captures (fit-images), where the normal is free.
  bool normal_prior = false;
  // Outliers from the model's own prediction (shadows, inter-reflections, clipped or saturated
  // highlights): after the fit, samples more than `outlier_sigmas` robust σ (1.4826 · MAD of the
  // relative residuals, never below 0.5 %) from it are dropped and the texel refitted, at
  // most a quarter of them. Off: only samples far darker than predicted by fixed margins.
  bool robust_outliers = false;
  double outlier_sigmas = 3.0;
  // The lobe's colour chosen by evidence: Lambert alone, a neutral lobe or a coloured one. A
  // cluster takes its seeding fits' majority, each choosing by four-fold held-out error over its
  // light directions; a texel keeps its cluster's unless another model's BIC (ward_bic) is lower
  // by `strong_evidence` (10: "very strong", Kass & Raftery 1995), and turns coloured only in a
  // coloured cluster. Off: every texel as options.ward.lobe says (per band by default).
  bool choose_lobe = true;
  double strong_evidence = 10;
};

struct SvbrdfFitResult {
  std::size_t width = 0, height = 0, bands = 0;
  std::vector<WardShape> shape;      // per texel, holder frame
  std::vector<float> kd, ks;         // per texel × band
  std::vector<float> rel_rms;        // per texel, RMS relative residual of its samples
  std::vector<std::uint16_t> iterations;
  std::vector<std::uint8_t> flag;    // TexelFitFlag
  std::vector<std::int32_t> cluster; // per texel, the seed it was fitted from (an index into seeds); −1: none
  std::vector<std::uint8_t> lobe;    // per texel, its LobeColour
  std::vector<ClusterSeed> seeds;
  std::vector<std::size_t> tiles_left;  // neither saved before nor assigned to this run (FitCheckpoint::assigned)
  std::array<double, 3> pass_seconds{};  // of the three passes (the third's until its barrier)
};

// Rows of texels with their samples, built on demand, so the fit streams the sample store in
// tiles and memory stays bounded by one tile's samples (a 1024² scan's store would not fit).
// Every tile must list the same bands.
struct TiledSamples {
  std::size_t width = 0, height = 0, rows_per_tile = 1;
  std::vector<SampleBand> bands;
  std::function<std::shared_ptr<const SampleStore>(std::size_t row_begin, std::size_t row_end)> build;
  std::size_t tiles() const { return (height + rows_per_tile - 1) / rows_per_tile; }
};

// Finished tiles of an interrupted fit: load returns true (and fills the tile's slice, a
// width × rows result) for a tile done before; save is called as each tile finishes.
// `assigned`, when set, says which tiles not saved yet this run fits (a shard's or rank's share;
// none for an assembly); `barrier`, when set, is called once this run's own tiles are saved (MPI:
// waits for every rank's), then the others are read back, and those still missing are left
// unfitted and listed in SvbrdfFitResult::tiles_left.
struct FitCheckpoint {
  std::function<bool(std::size_t tile, SvbrdfFitResult& slice)> load;
  std::function<void(std::size_t tile, const SvbrdfFitResult& slice)> save;
  std::function<bool(std::size_t tile)> assigned;
  std::function<void()> barrier;
  // Walk the tiles in order of their estimated fitting cost, largest first, not by index: for
  // ranks that take tiles in turn (`assigned` a claim), the longest-processing-time rule that
  // keeps them finishing together. The result is the same either way.
  bool costliest_first = false;
};

// Three passes over the tiles: photometric stereo and features (then clusters over all
// texels), the seeding fits of each cluster's candidates, and the per-texel fit of each tile.
// progress(done, total) counts texels of the last pass, called from the calling thread.
// `share`: the first two passes' tiles computed by the ranks in turn and joined on every rank
// (the third's are shared through `checkpoint`); the same result for any rank count.
SvbrdfFitResult fit_svbrdf(const TiledSamples& samples, const SvbrdfFitOptions& options,
                           const std::function<void(std::size_t, std::size_t)>& progress = {}, const FitCheckpoint& checkpoint = {},
                           const RankShare& share = {});
// The same on a store held whole (one tile).
SvbrdfFitResult fit_svbrdf(const SampleStore& store, const SvbrdfFitOptions& options,
                           const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace spax
