#include "fit/svbrdf/svbrdf_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "fit/svbrdf/photometric_stereo.hpp"
#include "spectral/bytes.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"
#include "spectral/stage_clock.hpp"
#include "spectral/median.hpp"

namespace spax {
namespace {

constexpr double kMaxNormalChange = 30 * M_PI / 180;  // from the photometric-stereo normal
constexpr double kMinOutlierSigma = 0.005;           // relative: about twice 8-bit mid-grey's quantisation noise (0.23 %)
constexpr double kMinNormalSigma = 0.1 * M_PI / 180;   // photometric stereo is never trusted past 0.1°
constexpr double kAnisotropic = 1.3;                   // αy / αx of a cluster fitted with several φ starts
constexpr double kShadowed = 0.5, kShadowResidual = 0.3;  // a sample under half its prediction, by 0.3 relative: unseen shadow
// The least spreads of the priors (so a cluster whose few seeding fits agree does not pin its
// texels): 1 % in α, 0.01 in ks, 0.05 in logit F0.
constexpr double kMinAlphaSpread = 0.01, kMinKsSpread = 0.01, kMinF0Spread = 0.05;
constexpr double kConductorFloor = 0.2;  // a coloured lobe's least band ks, as a share of its largest

double logit_of(double p) {
  const double q = std::clamp(p, 1e-6, 1 - 1e-6);
  return std::log(q / (1 - q));
}

// Per texel: the white band's albedo, its largest excess over the Lambertian fit (a specular
// indicator), and each other band's median of value / cos θi (its diffuse colour).
std::vector<float> texel_features(const SampleStore& store, const PhotometricNormals& ps, std::uint16_t white, std::size_t& dims) {
  dims = 2 + (store.bands.size() - 1);
  std::vector<float> f(store.texels() * dims, 0.0f);
  parallel_for(store.texels(), [&](std::size_t b, std::size_t e) {
    std::vector<std::vector<double>> ratios(store.bands.size());
    for (std::size_t t = b; t < e; ++t) {
      if (!ps.solved[t]) continue;
      double excess = 0;
      for (auto& r : ratios) r.clear();
      for (const Sample& s : store.of(t)) {
        const double c = ps.normal[t].dot(s.wi);
        if (s.band == white) excess = std::max(excess, (s.value - ps.albedo[t] * c) / std::max(ps.albedo[t], 1e-3f));
        else if (c > 0.2) ratios[s.band].push_back(s.value / c);
      }
      float* row = &f[t * dims];
      row[0] = ps.albedo[t], row[1] = static_cast<float>(std::log1p(std::max(excess, 0.0)));
      std::size_t k = 2;
      for (std::size_t band = 0; band < store.bands.size(); ++band)
        if (band != white) row[k++] = static_cast<float>(median(ratios[band], 0.0));
    }
  });
  return f;
}

// Whether per-band ks could be a conductor's: a metal reflects in every visible band (gold and
// copper keep over a third of their red reflectance in the blue), so a lobe that is bright in one
// band and near zero in another is a misfit (an offset in a dark band, relief), not a colour.
bool conductor_like(const std::vector<double>& ks) {
  const auto [lo, hi] = std::minmax_element(ks.begin(), ks.end());
  return !ks.empty() && *hi > 0 && *lo >= kConductorFloor * *hi;
}

struct TexelFitter {
  const SampleStore& store;
  std::size_t first;  // the global index of the store's texel 0
  const SvbrdfFitOptions& options;
  WardObservations obs;
  WardFitWorkspace work;

  // The best of fits from each start (lowest cost), then without unseen shadows.
  WardTexelFit best_fit(std::size_t t, const std::vector<WardShape>& starts, const WardFitSettings& set) {
    obs.assign(store.of(t - first), store.bands.size(), set.epsilon);
    WardTexelFit best;
    best.cost = INFINITY;
    for (const WardShape& s : starts) {
      WardTexelFit f = fit_ward_texel(obs, s, set, work);
      if (f.cost < best.cost) best = std::move(f);
    }
    return without_unseen_shadows(std::move(best), set);
  }

  // The better fit from the two starts with the lowest cost before any step (the samples assigned).
  WardTexelFit fit_from_best_starts(const std::vector<WardShape>& starts, const WardFitSettings& set) {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t k = 0; k < starts.size(); ++k) order.emplace_back(evaluate_ward_shape(obs, starts[k], set, work).cost, k);
    std::sort(order.begin(), order.end());
    WardTexelFit best;
    best.cost = INFINITY;
    for (std::size_t k = 0; k < std::min<std::size_t>(2, order.size()); ++k)
      if (WardTexelFit f = fit_ward_texel(obs, starts[order[k].second], set, work); f.cost < best.cost || !std::isfinite(best.cost)) best = std::move(f);
    return best;
  }

  // Once more without the samples the fit predicts worst: beyond `sigmas` robust σ of the
  // relative residuals (never below 0.5 %), darker (shadows) or brighter (inter-reflections,
  // clipped highlights), at most a quarter of them; three rounds at most.
  WardTexelFit without_outliers(WardTexelFit best, const WardFitSettings& set, double sigmas) {
    if (!std::isfinite(best.cost)) return best;
    const std::size_t n = obs.size();
    std::vector<double> residual(n), sorted;
    std::size_t dropped_total = 0;
    for (int round = 0; round < 3; ++round) {
      sorted.clear();
      for (std::size_t k = 0; k < n; ++k) {
        const double model = ward_model_value(best.shape, best.kd[obs.band[k]], best.ks[obs.band[k]], set, obs.wi[k], obs.wo[k]);
        residual[k] = (obs.value[k] - model) * obs.scale[k];
        if (obs.scale[k] > 0) sorted.push_back(std::abs(residual[k]));
      }
      const double sigma = std::max(1.4826 * median(sorted, 0.0), kMinOutlierSigma);
      std::vector<std::pair<double, std::size_t>> worst;
      for (std::size_t k = 0; k < n; ++k)
        if (obs.scale[k] > 0 && std::abs(residual[k]) > sigmas * sigma) worst.emplace_back(std::abs(residual[k]), k);
      const std::size_t room = n / 4 > dropped_total ? n / 4 - dropped_total : 0;
      if (worst.empty() || room == 0) break;
      std::sort(worst.rbegin(), worst.rend());
      if (worst.size() > room) worst.resize(room);
      for (const auto& [r, k] : worst) obs.scale[k] = 0;
      dropped_total += worst.size();
      WardTexelFit refit = fit_ward_texel(obs, best.shape, set, work);
      if (!std::isfinite(refit.cost)) break;
      refit.rel_rms *= std::sqrt(static_cast<double>(n) / static_cast<double>(n - dropped_total));
      best = std::move(refit);
    }
    return best;
  }

  // Of a fit with a lobe per band, the same samples fitted from its shape with one neutral lobe and
  // with Lambert alone: the lowest BIC (ward_bic). A seeding candidate (`expected` nullopt) weighs
  // the three alike. A texel takes its cluster's lobe (`expected`, whose shape the cluster gives)
  // unless another has a BIC lower by options.strong_evidence, and never a coloured lobe when its
  // cluster's is not (a conductor is a material, not a texel: one band's misfit in a matte
  // cluster must not paint a glint). Without options.choose_lobe, the fit as given.
  std::pair<WardTexelFit, LobeColour> chosen_lobe(WardTexelFit given, const WardFitSettings& set, std::optional<LobeColour> expected) {
    if (!options.choose_lobe || !std::isfinite(given.cost)) return {std::move(given), set.lobe};
    double used = 0;
    for (double s : obs.scale) used += s > 0;
    std::array<WardTexelFit, 3> fits;
    fits[2] = std::move(given);
    double best_score = INFINITY;
    LobeColour best = expected.value_or(LobeColour::coloured);
    for (LobeColour lobe : {LobeColour::none, LobeColour::neutral, LobeColour::coloured}) {
      if (lobe == LobeColour::coloured && expected && *expected != LobeColour::coloured) continue;
      WardFitSettings s = set;
      s.lobe = lobe;
      WardTexelFit& f = fits[static_cast<std::size_t>(lobe)];
      if (lobe != LobeColour::coloured) f = fit_ward_texel(obs, fits[2].shape, s, work);
      if (!std::isfinite(f.cost)) continue;
      if (lobe == LobeColour::coloured && !conductor_like(f.ks)) continue;
      f.rel_rms = used > 0 ? std::sqrt(f.data_cost / used) : 0.0;
      const bool clusters = expected && lobe == *expected;
      const double score = ward_bic(obs, f, s, clusters) + (expected && !clusters ? options.strong_evidence : 0.0);
      if (score < best_score) best_score = score, best = lobe;  // ties: the simpler model
    }
    return {std::move(fits[static_cast<std::size_t>(best)]), best};
  }

  // Of the three lobes, the one that best predicts samples it was not fitted to: four folds by
  // light direction (a light's bands fall in one fold), each model refitted from `given`'s shape
  // on the other three and its squared relative errors summed on the held-out fold (ties, to a
  // millionth: the simpler). For a cluster's seeding candidates: with a dozen lights an information criterion
  // lets a lobe fitted to misfit (relief, inter-reflection, a dark band's offset) win; a
  // prediction of unseen light does not.
  LobeColour held_out_lobe(const WardTexelFit& given, const WardFitSettings& set) {
    constexpr int kFolds = 4;
    const std::size_t n = obs.size();
    const std::vector<double> scale = obs.scale;
    std::vector<int> fold(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto q = [](double v) { return static_cast<std::uint64_t>(std::llround(v * 1e4) + (1 << 20)); };
      const std::uint64_t h = q(obs.wi[k].x()) * 73856093u ^ q(obs.wi[k].y()) * 19349663u ^ q(obs.wi[k].z()) * 83492791u;
      fold[k] = static_cast<int>(h % kFolds);
    }
    double best = INFINITY;
    LobeColour chosen = LobeColour::none;
    for (LobeColour lobe : {LobeColour::none, LobeColour::neutral, LobeColour::coloured}) {
      WardFitSettings s = set;
      s.lobe = lobe;
      double error = 0;
      bool usable = true;
      for (int q = 0; q < kFolds && usable; ++q) {
        for (std::size_t k = 0; k < n; ++k) obs.scale[k] = fold[k] == q ? 0.0 : scale[k];
        const WardTexelFit f = fit_ward_texel(obs, given.shape, s, work);
        usable = std::isfinite(f.cost) && (lobe != LobeColour::coloured || conductor_like(f.ks));
        for (std::size_t k = 0; k < n && usable; ++k) {
          if (fold[k] != q || scale[k] <= 0) continue;
          const double r = (obs.value[k] - ward_model_value(f.shape, f.kd[obs.band[k]], f.ks[obs.band[k]], s, obs.wi[k], obs.wo[k])) * scale[k];
          error += r * r;
        }
      }
      obs.scale = scale;
      if (usable && error < best * (1 - 1e-6)) best = error, chosen = lobe;  // the richer must predict better, not equal (one band: coloured is neutral)
    }
    return chosen;
  }

  // Once more without the samples far darker than the fit predicts (shadows the height raster
  // missed: light blocked by relief it does not resolve), if there are any.
  WardTexelFit without_unseen_shadows(WardTexelFit best, const WardFitSettings& set) {
    if (!std::isfinite(best.cost)) return best;
    std::size_t dropped = 0;
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const double model = ward_model_value(best.shape, best.kd[obs.band[k]], best.ks[obs.band[k]], set, obs.wi[k], obs.wo[k]);
      if (obs.value[k] < kShadowed * model && (model - obs.value[k]) * obs.scale[k] > kShadowResidual) obs.scale[k] = 0, ++dropped;
    }
    if (dropped == 0) return best;
    WardTexelFit refit = fit_ward_texel(obs, best.shape, set, work);
    refit.rel_rms *= std::sqrt(static_cast<double>(obs.size()) / static_cast<double>(obs.size() - std::min(dropped, obs.size() - 1)));
    return refit;
  }
};

bool plausible(const WardTexelFit& f, const Eigen::Vector3d& ps_normal) {
  if (!std::isfinite(f.cost) || !f.shape.frame.allFinite() || !std::isfinite(f.shape.alpha_x) || !std::isfinite(f.shape.alpha_y)) return false;
  for (std::size_t b = 0; b < f.kd.size(); ++b)
    if (!std::isfinite(f.kd[b]) || !std::isfinite(f.ks[b])) return false;
  return f.shape.frame.col(2).dot(ps_normal) > std::cos(kMaxNormalChange) && f.shape.frame.col(2).z() > 0;
}

// A cluster's seeding candidates: a spread of the half of its texels with the most highlight
// evidence (the largest specular excess), where the lobe is observed.
std::vector<std::size_t> seed_candidates(std::vector<std::size_t> members, const std::vector<float>& features, std::size_t dims, std::size_t count) {
  std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) { return features[a * dims + 1] > features[b * dims + 1]; });
  members.resize(std::max<std::size_t>(std::min(members.size(), count), members.size() / 2));
  std::vector<std::size_t> out;
  const std::size_t n = std::min(count, members.size());
  for (std::size_t k = 0; k < n; ++k) out.push_back(members[k * members.size() / n]);
  return out;
}

struct SeedFit {
  WardShape shape;
  double rel_rms;
  std::vector<double> ks;
  LobeColour lobe = LobeColour::coloured;
};

// A candidate's fit from generic isotropic starts (nullopt if implausible).
std::optional<SeedFit> seed_fit(std::size_t t, const Eigen::Vector3d& normal, TexelFitter& fitter) {
  std::vector<WardShape> starts;
  for (double alpha : {0.03, 0.1, 0.3}) starts.push_back({ward_frame(normal, 0), alpha, alpha, 0.1});
  const WardTexelFit f = fitter.best_fit(t, starts, fitter.options.ward);
  if (!plausible(f, normal)) return std::nullopt;
  if (!fitter.options.choose_lobe) return SeedFit{f.shape, f.rel_rms, f.ks, fitter.options.ward.lobe};
  const LobeColour lobe = fitter.held_out_lobe(f, fitter.options.ward);
  WardFitSettings set = fitter.options.ward;
  set.lobe = lobe;
  WardTexelFit chosen = lobe == LobeColour::coloured ? f : fit_ward_texel(fitter.obs, f.shape, set, fitter.work);
  if (lobe != LobeColour::coloured) {
    double used = 0;
    for (double s : fitter.obs.scale) used += s > 0;
    chosen.rel_rms = used > 0 ? std::sqrt(chosen.data_cost / used) : 0.0;
  }
  return SeedFit{chosen.shape, chosen.rel_rms, chosen.ks, lobe};
}

// The seed from its candidates' fits: the better-fitting half (texels on sub-texel relief fit
// badly and are left out), then the medians of ln αx, ln αy, F0 and ks and the doubled-angle
// mean of φ; its typical residual is theirs.
ClusterSeed seed_of(const std::vector<SeedFit>& fits, std::size_t bands) {
  std::vector<double> residuals;
  for (const SeedFit& c : fits) residuals.push_back(c.rel_rms);
  const double cut = median(residuals, 0.0);
  std::vector<double> lax, lay, f0;
  std::vector<std::vector<double>> ks(bands);
  double c2 = 0, s2 = 0;
  std::array<std::size_t, 3> votes{};
  for (const SeedFit& c : fits) {
    if (c.rel_rms > cut) continue;
    ++votes[static_cast<std::size_t>(c.lobe)];
    for (std::size_t b = 0; b < bands; ++b) ks[b].push_back(c.ks[b]);
    lax.push_back(std::log(c.shape.alpha_x)), lay.push_back(std::log(c.shape.alpha_y)), f0.push_back(c.shape.f0);
    const double phi = ward_shape_phi(c.shape);
    c2 += std::cos(2 * phi), s2 += std::sin(2 * phi);
  }
  ClusterSeed seed;
  seed.shape.alpha_x = std::exp(median(lax, std::log(0.1)));  // 0.1 and 0.04: no candidate fitted
  seed.shape.alpha_y = std::exp(median(lay, std::log(0.1)));
  seed.shape.f0 = median(f0, 0.04);
  std::vector<double> d_alpha, d_ks, d_f0;
  for (double v : lax) d_alpha.push_back(std::abs(v - std::log(seed.shape.alpha_x)));
  for (double v : lay) d_alpha.push_back(std::abs(v - std::log(seed.shape.alpha_y)));
  for (double v : f0) d_f0.push_back(std::abs(logit_of(v) - logit_of(seed.shape.f0)));
  for (auto& k : ks) seed.ks.push_back(median(k, 0.0));
  // The lobe most of them chose (ties: the simpler), and with it the ks prior's colour.
  seed.lobe = fits.empty() ? LobeColour::coloured : LobeColour::none;
  for (LobeColour lobe : {LobeColour::neutral, LobeColour::coloured})
    if (votes[static_cast<std::size_t>(lobe)] > votes[static_cast<std::size_t>(seed.lobe)]) seed.lobe = lobe;
  if (seed.lobe == LobeColour::none) std::fill(seed.ks.begin(), seed.ks.end(), 0.0);
  if (seed.lobe == LobeColour::neutral && !seed.ks.empty())
    std::fill(seed.ks.begin(), seed.ks.end(), std::accumulate(seed.ks.begin(), seed.ks.end(), 0.0) / static_cast<double>(seed.ks.size()));
  for (std::size_t b = 0; b < bands; ++b)
    for (double v : ks[b]) d_ks.push_back(std::abs(v - seed.ks[b]));
  constexpr double kMadToSigma = 1.4826;
  seed.alpha_spread = kMadToSigma * median(d_alpha, INFINITY), seed.ks_spread = kMadToSigma * median(d_ks, INFINITY);
  seed.f0_spread = kMadToSigma * median(d_f0, INFINITY);
  seed.phi = 0.5 * std::atan2(s2, c2);
  seed.anisotropic = seed.shape.alpha_y > kAnisotropic * seed.shape.alpha_x;
  seed.rel_rms = median(residuals, 0.0);
  return seed;
}

// A cluster's seeds: one, or two when its candidates' lobes fall into two groups (clusters on
// colour and highlight strength can hold two materials: a glaze and a brushed metal inlay of
// the same tint, whose lobes differ several-fold). Two-means on (ln αx, ln αy); the split is
// kept when each group has at least an eighth of the fits and they differ by over 1.5× in αx or αy.
std::vector<ClusterSeed> seeds_of(const std::vector<SeedFit>& fits, std::size_t bands) {
  const std::size_t n = fits.size(), least = std::max<std::size_t>(4, n / 8);
  if (n < 2 * least) return {seed_of(fits, bands)};
  std::vector<Eigen::Vector2d> p;
  for (const SeedFit& f : fits) p.emplace_back(std::log(f.shape.alpha_x), std::log(f.shape.alpha_y));
  // Starts: the fit farthest from the first, then the one farthest from that.
  auto farthest = [&](const Eigen::Vector2d& from) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < n; ++k)
      if ((p[k] - from).squaredNorm() > (p[best] - from).squaredNorm()) best = k;
    return p[best];
  };
  Eigen::Vector2d centre[2];
  centre[0] = farthest(p[0]), centre[1] = farthest(centre[0]);
  std::vector<int> group(n, 0);
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Vector2d sum[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    std::size_t count[2] = {0, 0};
    for (std::size_t k = 0; k < n; ++k) {
      group[k] = (p[k] - centre[1]).squaredNorm() < (p[k] - centre[0]).squaredNorm();
      sum[group[k]] += p[k], ++count[group[k]];
    }
    if (count[0] == 0 || count[1] == 0) return {seed_of(fits, bands)};
    centre[0] = sum[0] / static_cast<double>(count[0]), centre[1] = sum[1] / static_cast<double>(count[1]);
  }
  std::vector<SeedFit> split[2];
  for (std::size_t k = 0; k < n; ++k) split[group[k]].push_back(fits[k]);
  const Eigen::Vector2d gap = (centre[1] - centre[0]).cwiseAbs();
  if (split[0].size() < least || split[1].size() < least || gap.maxCoeff() < std::log(1.5)) return {seed_of(fits, bands)};
  return {seed_of(split[0], bands), seed_of(split[1], bands)};
}

// The starts of a texel from its cluster: φ from the seed, and three more turns when the
// cluster is anisotropic (φ varies across a brushed region, and LM finds the nearest axis only).
std::vector<WardShape> starts_of(const ClusterSeed& seed, const Eigen::Vector3d& normal) {
  std::vector<WardShape> starts;
  const int turns = seed.anisotropic ? 4 : 1;
  for (int k = 0; k < turns; ++k) {
    WardShape s = seed.shape;
    s.frame = ward_frame(normal, seed.phi + k * M_PI / 4);
    starts.push_back(s);
  }
  return starts;
}

// The fit's settings with the empirical-Bayes priors toward a seed.
WardFitSettings prior_settings(const ClusterSeed& seed, const SvbrdfFitOptions& options) {
  WardFitSettings set = options.ward;
  set.prior = seed.shape, set.prior_ks = seed.ks;
  set.prior_weight = options.prior_scale * seed.rel_rms / std::max(seed.alpha_spread, kMinAlphaSpread);
  set.ks_prior_weight = options.prior_scale * seed.rel_rms / std::max(seed.ks_spread, kMinKsSpread);
  set.f0_prior_weight = options.prior_scale * seed.rel_rms / std::max(seed.f0_spread, kMinF0Spread);
  return set;
}

// A filled texel's settings: its seed's lobe colour (no priors: it is evaluated, not fitted).
WardFitSettings filled_settings(const ClusterSeed& seed, const SvbrdfFitOptions& options) {
  WardFitSettings set = options.ward;
  if (options.choose_lobe) set.lobe = seed.lobe;
  return set;
}

// The per-texel fit of one tile's texels (global indices first …): from each seed of its
// cluster, with the priors toward that seed, keeping the lowest cost (priors included); a texel
// whose fit is implausible or whose residual is far above its seed's typical one takes the seed's
// lobe at its own normal, or a fitted neighbour's lobe where that explains its samples better,
// kd and ks solved for it. The texel's cluster becomes its seed's index. `above`: the whole fit,
// final in the rows before this tile's.
SvbrdfFitResult fit_tile(const SampleStore& store, std::size_t first, const std::vector<ClusterSeed>& seeds,
                         const std::vector<std::vector<std::size_t>>& seeds_of_cluster, const std::vector<std::int32_t>& label,
                         const PhotometricNormals& ps, const SvbrdfFitOptions& options, const SvbrdfFitResult& above,
                         const std::function<void(std::size_t)>& progress) {
  const std::size_t n = store.texels(), bands = store.bands.size();
  SvbrdfFitResult r;
  r.width = store.width, r.height = store.height, r.bands = bands;
  r.shape.assign(n, WardShape{}), r.kd.assign(n * bands, 0.0f), r.ks.assign(n * bands, 0.0f);
  r.rel_rms.assign(n, 0.0f), r.iterations.assign(n, 0), r.flag.assign(n, kTexelUnseen), r.cluster.assign(n, -1);
  r.lobe.assign(n, static_cast<std::uint8_t>(LobeColour::none));
  std::vector<WardFitSettings> settings;  // per seed, once (they hold the seed's ks prior per band)
  for (const ClusterSeed& seed : seeds) settings.push_back(prior_settings(seed, options));
  const std::size_t batch = 4096;  // progress between batches
  for (std::size_t begin = 0; begin < n; begin += batch) {
    const std::size_t end = std::min(n, begin + batch);
    parallel_for_dynamic(end - begin, 64, [&](std::size_t b, std::size_t e) {
      TexelFitter fitter{store, first, options, {}, {}};
      std::vector<WardFitSettings> set_of = settings;  // this thread's, for the per-texel normal prior
      for (std::size_t i = begin + b; i < begin + e; ++i) {
        const std::size_t t = first + i;
        if (label[t] < 0) continue;
        const Eigen::Vector3d normal = ps.normal[t].cast<double>();
        fitter.obs.assign(store.of(i), bands, options.ward.epsilon);
        WardTexelFit f;
        f.cost = INFINITY;
        std::size_t chosen = seeds_of_cluster[static_cast<std::size_t>(label[t])].front();
        for (std::size_t index : seeds_of_cluster[static_cast<std::size_t>(label[t])]) {
          WardFitSettings& set = set_of[index];
          if (options.normal_prior) {  // no pull where photometric stereo's error is unknown
            const double sigma = ps.normal_sigma[t];
            set.prior_normal = normal, set.normal_prior_weight = std::isfinite(sigma) ? seeds[index].rel_rms / std::max(sigma, kMinNormalSigma) : 0.0;
          }
          WardTexelFit g = fitter.fit_from_best_starts(starts_of(seeds[index], normal), set);
          if (g.cost < f.cost || !std::isfinite(f.cost)) f = std::move(g), chosen = index;
        }
        const ClusterSeed& seed = seeds[chosen];
        WardFitSettings set = set_of[chosen];
        // ks on its bound with Fresnel while the data want a brighter lobe than ks ≤ 1 allows at
        // the seed's F0: the seed is another material's (a metal texel in a glaze cluster), and
        // its F0 and ks priors would hold the lobe too dim everywhere. Fit once more without them.
        if (options.ward.fresnel && lobe_held_by_bound(fitter.obs, f, set)) {
          set.f0_prior_weight = 0, set.ks_prior_weight = 0;
          if (WardTexelFit g = fit_ward_texel(fitter.obs, f.shape, set, fitter.work); std::isfinite(g.cost) && g.rel_rms <= f.rel_rms) f = std::move(g);
        }
        f = options.robust_outliers ? fitter.without_outliers(std::move(f), set, options.outlier_sigmas) : fitter.without_unseen_shadows(std::move(f), set);
        LobeColour lobe = set.lobe;
        std::tie(f, lobe) = fitter.chosen_lobe(std::move(f), set, seed.lobe);
        r.flag[i] = kTexelFitted, r.cluster[i] = static_cast<std::int32_t>(chosen);
        if (!plausible(f, normal) || f.rel_rms > 4 * seed.rel_rms + 0.02) {
          fitter.obs.assign(store.of(i), bands, options.ward.epsilon);
          const WardFitSettings fill = filled_settings(seed, options);
          f = evaluate_ward_shape(fitter.obs, starts_of(seed, normal).front(), fill, fitter.work);
          f.iterations = 0, r.flag[i] = kTexelFilled, lobe = fill.lobe;
        }
        r.lobe[i] = static_cast<std::uint8_t>(lobe);
        r.shape[i] = f.shape, r.rel_rms[i] = static_cast<float>(f.rel_rms), r.iterations[i] = static_cast<std::uint16_t>(std::min(f.iterations, 65535));
        for (std::size_t band = 0; band < bands; ++band) r.kd[i * bands + band] = static_cast<float>(f.kd[band]), r.ks[i * bands + band] = static_cast<float>(f.ks[band]);
      }
    });
    if (progress) progress(end);
  }
  // A texel whose own fit failed may sit in a material its seed does not describe (a metal texel
  // clustered with the glaze around it): its samples also try the lobe of each fitted neighbour
  // on its row and the row above (final whatever the tiling: rows above this tile's are in
  // `above`), and keep whichever shape, its seed's or a neighbour's, explains them best. Reads
  // only texels fitted in the first pass, so the result is the same for any thread count.
  const std::size_t width = r.width;
  parallel_for_dynamic(n, 64, [&](std::size_t b, std::size_t e) {
    TexelFitter fitter{store, first, options, {}, {}};
    for (std::size_t i = b; i < e; ++i) {
      if (r.flag[i] != kTexelFilled) continue;
      const std::size_t x = i % width, y = (first + i) / width;  // y: the row in the whole raster
      fitter.obs.assign(store.of(i), bands, options.ward.epsilon);
      const WardFitSettings fill = filled_settings(seeds[static_cast<std::size_t>(r.cluster[i])], options);
      WardTexelFit best = evaluate_ward_shape(fitter.obs, r.shape[i], fill, fitter.work);
      bool better = false;
      for (std::size_t ny = y > 0 ? y - 1 : 0; ny <= y; ++ny)
        for (std::size_t nx = x > 0 ? x - 1 : 0; nx <= std::min(x + 1, width - 1); ++nx) {
          const std::size_t g = ny * width + nx;
          if (g == first + i) continue;
          const bool here = g >= first;
          if ((here ? r.flag[g - first] : above.flag[g]) != kTexelFitted) continue;
          WardTexelFit fit = evaluate_ward_shape(fitter.obs, here ? r.shape[g - first] : above.shape[g], fill, fitter.work);
          if (fit.cost < best.cost) best = std::move(fit), better = true;
        }
      if (!better) continue;
      r.shape[i] = best.shape, r.rel_rms[i] = static_cast<float>(best.rel_rms);
      for (std::size_t band = 0; band < bands; ++band) r.kd[i * bands + band] = static_cast<float>(best.kd[band]), r.ks[i * bands + band] = static_cast<float>(best.ks[band]);
    }
  });
  return r;
}

}  // namespace

SvbrdfFitResult fit_svbrdf(const TiledSamples& samples, const SvbrdfFitOptions& options, const std::function<void(std::size_t, std::size_t)>& progress,
                           const FitCheckpoint& checkpoint, const RankShare& share) {
  if (samples.bands.empty()) throw InputError("SVBRDF fit: the sample store has no bands");
  const std::size_t width = samples.width, texels = samples.width * samples.height, bands = samples.bands.size();
  SvbrdfFitResult r;
  r.width = samples.width, r.height = samples.height, r.bands = bands;
  r.shape.assign(texels, WardShape{}), r.kd.assign(texels * bands, 0.0f), r.ks.assign(texels * bands, 0.0f);
  r.rel_rms.assign(texels, 0.0f), r.iterations.assign(texels, 0), r.flag.assign(texels, kTexelUnseen), r.cluster.assign(texels, -1);
  r.lobe.assign(texels, static_cast<std::uint8_t>(LobeColour::none));
  auto tile_rows = [&](std::size_t tile) {
    const std::size_t begin = tile * samples.rows_per_tile;
    return std::pair{begin, std::min(samples.height, begin + samples.rows_per_tile)};
  };
  auto tile_store = [&](std::size_t tile) {
    const auto [begin, end] = tile_rows(tile);
    std::shared_ptr<const SampleStore> s = samples.build(begin, end);
    if (!s || s->width != width || s->height != end - begin || s->bands.size() != bands)
      throw std::logic_error("fit_svbrdf: a tile's store does not match its rows");
    return s;
  };

  StageClock clock;
  // Pass 1: photometric stereo and the clustering features, tile by tile.
  PhotometricNormals ps{std::vector<Eigen::Vector3f>(texels, Eigen::Vector3f::UnitZ()), std::vector<float>(texels, 0.0f),
                        std::vector<std::uint8_t>(texels, 0), std::vector<float>(texels, 0.0f), std::vector<float>(texels, 0.0f)};
  std::vector<float> features;
  std::vector<std::uint8_t> valid(texels, 0);
  std::vector<std::uint32_t> sample_count(texels, 0);
  std::size_t dims = 0, valid_count = 0;
  const std::uint16_t white = white_band(samples.bands);
  // Each tile's per-texel results, as bytes a rank hands the others (RankShare).
  auto pass1 = [&](std::size_t tile) {
    const auto store = tile_store(tile);
    const PhotometricNormals tp = photometric_stereo(*store, white);
    std::size_t tile_dims = 0;
    const std::vector<float> tf = texel_features(*store, tp, white, tile_dims);
    std::string bytes;
    put(bytes, static_cast<std::uint64_t>(tile_dims));
    for (std::size_t t = 0; t < store->texels(); ++t) {
      put(bytes, tp.normal[t].x()), put(bytes, tp.normal[t].y()), put(bytes, tp.normal[t].z());
      put(bytes, tp.albedo[t]), put(bytes, tp.solved[t]), put(bytes, tp.residual[t]), put(bytes, tp.normal_sigma[t]);
      put(bytes, static_cast<std::uint32_t>(store->of(t).size()));
    }
    put_all(bytes, tf);
    return bytes;
  };
  share_items(share, samples.tiles(), pass1, [&](std::size_t tile, const std::string& bytes) {
    const auto [row_begin, row_end] = tile_rows(tile);
    const std::size_t first = row_begin * width, count = (row_end - row_begin) * width;
    ByteReader in(bytes);
    dims = in.get<std::uint64_t>();
    for (std::size_t t = first; t < first + count; ++t) {
      ps.normal[t].x() = in.get<float>(), ps.normal[t].y() = in.get<float>(), ps.normal[t].z() = in.get<float>();
      ps.albedo[t] = in.get<float>(), ps.solved[t] = in.get<std::uint8_t>(), ps.residual[t] = in.get<float>(), ps.normal_sigma[t] = in.get<float>();
      sample_count[t] = in.get<std::uint32_t>();
      valid_count += valid[t] = ps.solved[t] && sample_count[t] >= options.min_samples;
    }
    const std::vector<float> tf = in.get_all<float>(count * dims);
    features.insert(features.end(), tf.begin(), tf.end());
  });
  if (valid_count == 0) throw InputError("SVBRDF fit: no texel has " + std::to_string(options.min_samples) + " samples and a photometric-stereo normal");
  r.pass_seconds[0] = clock.lap();
  const TexelClusters clusters = cluster_texels(features, dims, valid, std::min(options.clusters, valid_count));
  const std::size_t k = clusters.sizes.size();

  // Pass 2: each cluster's seeding candidates, fitted in the tile that holds them.
  std::vector<std::vector<std::size_t>> members(k);
  for (std::size_t t = 0; t < texels; ++t)
    if (clusters.label[t] >= 0) members[static_cast<std::size_t>(clusters.label[t])].push_back(t);
  std::vector<std::size_t> candidates;
  for (std::size_t c = 0; c < k; ++c)
    for (std::size_t t : seed_candidates(members[c], features, dims, 2 * options.seed_texels)) candidates.push_back(t);
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::optional<SeedFit>> candidate_fits(candidates.size());
  struct CandidateTile {
    std::size_t tile, begin, end;  // candidates [begin, end) lie in the tile
  };
  std::vector<CandidateTile> holding;
  for (std::size_t tile = 0, i = 0; tile < samples.tiles() && i < candidates.size(); ++tile) {
    std::size_t j = i;
    while (j < candidates.size() && candidates[j] < tile_rows(tile).second * width) ++j;
    if (j > i) holding.push_back({tile, i, j});
    i = j;
  }
  auto pass2 = [&](std::size_t h) {
    const CandidateTile& c = holding[h];
    const auto store = tile_store(c.tile);
    std::vector<std::optional<SeedFit>> fits(c.end - c.begin);
    parallel_for_dynamic(fits.size(), 1, [&](std::size_t b, std::size_t e) {
      TexelFitter fitter{*store, tile_rows(c.tile).first * width, options, {}, {}};
      for (std::size_t q = b; q < e; ++q) fits[q] = seed_fit(candidates[c.begin + q], ps.normal[candidates[c.begin + q]].cast<double>(), fitter);
    });
    std::string bytes;
    for (const std::optional<SeedFit>& f : fits) {
      put(bytes, static_cast<std::uint8_t>(f.has_value()));
      if (!f) continue;
      put_all(bytes, std::vector<double>(f->shape.frame.data(), f->shape.frame.data() + 9));
      put(bytes, f->shape.alpha_x), put(bytes, f->shape.alpha_y), put(bytes, f->shape.f0), put(bytes, f->rel_rms);
      put(bytes, static_cast<std::uint64_t>(f->ks.size())), put_all(bytes, f->ks), put(bytes, static_cast<std::uint8_t>(f->lobe));
    }
    return bytes;
  };
  share_items(share, holding.size(), pass2, [&](std::size_t h, const std::string& bytes) {
    ByteReader in(bytes);
    for (std::size_t q = holding[h].begin; q < holding[h].end; ++q) {
      if (!in.get<std::uint8_t>()) continue;
      SeedFit f;
      const std::vector<double> frame = in.get_all<double>(9);
      std::copy(frame.begin(), frame.end(), f.shape.frame.data());
      f.shape.alpha_x = in.get<double>(), f.shape.alpha_y = in.get<double>(), f.shape.f0 = in.get<double>(), f.rel_rms = in.get<double>();
      f.ks = in.get_all<double>(in.get<std::uint64_t>());
      f.lobe = static_cast<LobeColour>(in.get<std::uint8_t>());
      candidate_fits[q] = std::move(f);
    }
  });
  std::vector<std::vector<std::size_t>> seeds_of_cluster(k);
  for (std::size_t c = 0; c < k; ++c) {
    std::vector<SeedFit> fits;
    for (std::size_t q = 0; q < candidates.size(); ++q)
      if (candidate_fits[q] && clusters.label[candidates[q]] == static_cast<std::int32_t>(c)) fits.push_back(*candidate_fits[q]);
    // Where most of a cluster's candidates show a lobe, the few whose samples show none (on
    // relief, in shadow) would seed a Lambert group of a glossy material: they are left out.
    const std::size_t lobe_free = static_cast<std::size_t>(std::count_if(fits.begin(), fits.end(), [](const SeedFit& f) { return f.lobe == LobeColour::none; }));
    if (options.choose_lobe && 2 * lobe_free < fits.size())
      fits.erase(std::remove_if(fits.begin(), fits.end(), [](const SeedFit& f) { return f.lobe == LobeColour::none; }), fits.end());
    for (ClusterSeed& seed : seeds_of(fits, bands)) {
      seed.cluster = c;
      seeds_of_cluster[c].push_back(r.seeds.size()), r.seeds.push_back(std::move(seed));
    }
  }

  r.pass_seconds[1] = clock.lap();  // with the clustering
  // Pass 3: per texel, tile by tile. A tile saved before (by an interrupted run, or a shard) is
  // read back; of the others, this run fits those assigned to it, then (after the barrier, when
  // every rank has saved its own) reads back the rest, or leaves them in tiles_left.
  std::size_t done = 0;
  std::vector<char> in_r(samples.tiles(), 0);
  auto place = [&](std::size_t tile, const SvbrdfFitResult& slice) {
    const auto [row_begin, row_end] = tile_rows(tile);
    const std::size_t first = row_begin * width, count = (row_end - row_begin) * width;
    if (slice.width != width || slice.height != row_end - row_begin || slice.bands != bands || slice.shape.size() != count || slice.lobe.size() != count)
      throw InputError("SVBRDF fit: the saved tile " + std::to_string(tile) + " does not match this fit; remove the checkpoint folder");
    for (std::size_t t = 0; t < count; ++t) {
      r.shape[first + t] = slice.shape[t], r.rel_rms[first + t] = slice.rel_rms[t], r.iterations[first + t] = slice.iterations[t], r.flag[first + t] = slice.flag[t];
      r.cluster[first + t] = slice.cluster[t], r.lobe[first + t] = slice.lobe[t];
      for (std::size_t b = 0; b < bands; ++b) r.kd[(first + t) * bands + b] = slice.kd[t * bands + b], r.ks[(first + t) * bands + b] = slice.ks[t * bands + b];
    }
    in_r[tile] = 1, done += count;
    if (progress) progress(done, texels);
  };
  auto read_back = [&](std::size_t tile) {
    SvbrdfFitResult slice;
    if (!checkpoint.load || !checkpoint.load(tile, slice)) return false;
    place(tile, slice);
    return true;
  };
  std::vector<std::size_t> order(samples.tiles());
  std::iota(order.begin(), order.end(), 0);
  if (checkpoint.costliest_first) {
    // A texel's fit costs about its samples times its cluster's seeds (each fitted from its starts).
    std::vector<double> cost(samples.tiles(), 0.0);
    for (std::size_t t = 0; t < texels; ++t)
      if (clusters.label[t] >= 0)
        cost[t / width / samples.rows_per_tile] += static_cast<double>(sample_count[t]) * static_cast<double>(seeds_of_cluster[static_cast<std::size_t>(clusters.label[t])].size());
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  }
  for (std::size_t tile : order) {
    if (read_back(tile) || (checkpoint.assigned && !checkpoint.assigned(tile))) continue;
    const auto [row_begin, row_end] = tile_rows(tile);
    if (tile > 0 && !in_r[tile - 1]) {
      // Another run fits the tile above: its last row's first-pass lobes (what fit_tile's
      // neighbour pass reads) are fitted again here, the same bytes, so any sharing out of the
      // tiles gives the serial result.
      const std::size_t row = row_begin - 1;
      const SvbrdfFitResult last = fit_tile(*samples.build(row, row_begin), row * width, r.seeds, seeds_of_cluster, clusters.label, ps, options, r, {});
      for (std::size_t x = 0; x < width; ++x) r.shape[row * width + x] = last.shape[x], r.flag[row * width + x] = last.flag[x];
    }
    const SvbrdfFitResult slice = fit_tile(*tile_store(tile), row_begin * width, r.seeds, seeds_of_cluster, clusters.label, ps, options, r, [&](std::size_t d) {
      if (progress) progress(done + d, texels);
    });
    if (checkpoint.save) checkpoint.save(tile, slice);
    place(tile, slice);
  }
  r.pass_seconds[2] = clock.lap();
  if (checkpoint.barrier) checkpoint.barrier();
  for (std::size_t tile = 0; tile < samples.tiles(); ++tile)
    if (!in_r[tile] && !read_back(tile)) r.tiles_left.push_back(tile);
  return r;
}

SvbrdfFitResult fit_svbrdf(const SampleStore& store, const SvbrdfFitOptions& options, const std::function<void(std::size_t, std::size_t)>& progress) {
  TiledSamples whole;
  whole.width = store.width, whole.height = store.height, whole.rows_per_tile = std::max<std::size_t>(store.height, 1), whole.bands = store.bands;
  whole.build = [&](std::size_t, std::size_t) { return std::shared_ptr<const SampleStore>(&store, [](const SampleStore*) {}); };
  return fit_svbrdf(whole, options, progress);
}

}  // namespace spax
