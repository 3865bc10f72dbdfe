#include "fit/svbrdf_fit.hpp"

#include <algorithm>
#include <cmath>

#include "fit/photometric_stereo.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

constexpr double kMaxNormalChange = 30 * M_PI / 180;  // from the photometric-stereo normal
constexpr double kAnisotropic = 1.3;                   // αy / αx of a cluster fitted with several φ starts
constexpr double kShadowed = 0.5, kShadowResidual = 0.3;  // a sample under half its prediction, by 0.3 relative: unseen shadow

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::uint16_t white_band(const SampleStore& store) {
  for (std::size_t b = 0; b < store.bands.size(); ++b)
    if (store.bands[b].light_kind == "white") return static_cast<std::uint16_t>(b);
  return 0;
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
        if (band != white) row[k++] = static_cast<float>(median_of(ratios[band]));
    }
  });
  return f;
}

struct TexelFitter {
  const SampleStore& store;
  const SvbrdfFitOptions& options;
  WardObservations obs;
  WardFitWorkspace work;

  // The best of fits from each start (lowest cost); then once more without the samples far
  // darker than that fit predicts (shadows the height raster missed: light blocked by relief it
  // does not resolve), if there are any.
  WardTexelFit best_fit(std::size_t t, const std::vector<WardShape>& starts, const WardFitSettings& set) {
    obs.assign(store.of(t), store.bands.size(), set.epsilon);
    WardTexelFit best;
    best.cost = INFINITY;
    for (const WardShape& s : starts) {
      WardTexelFit f = fit_ward_texel(obs, s, set, work);
      if (f.cost < best.cost) best = std::move(f);
    }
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

// A cluster's seed, from per-texel fits (generic isotropic starts) of a spread of candidates
// from the half of its texels with the most highlight evidence (the largest specular excess):
// the better-fitting half of those (texels on sub-texel relief fit badly and are left out), then
// the medians of ln αx, ln αy and F0 and the doubled-angle mean of φ.
ClusterSeed seed_cluster(std::vector<std::size_t> members, const std::vector<float>& features, std::size_t dims, const PhotometricNormals& ps,
                         TexelFitter& fitter) {
  const SvbrdfFitOptions& o = fitter.options;
  std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) { return features[a * dims + 1] > features[b * dims + 1]; });
  members.resize(std::max<std::size_t>(std::min(members.size(), 2 * o.seed_texels), members.size() / 2));
  struct Candidate {
    WardShape shape;
    double rel_rms;
    std::vector<double> ks;
  };
  std::vector<Candidate> fits;
  const std::size_t n = std::min(2 * o.seed_texels, members.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t t = members[k * members.size() / n];
    std::vector<WardShape> starts;
    for (double alpha : {0.03, 0.1, 0.3}) starts.push_back({ward_frame(ps.normal[t].cast<double>(), 0), alpha, alpha, 0.1});
    const WardTexelFit f = fitter.best_fit(t, starts, o.ward);
    if (plausible(f, ps.normal[t].cast<double>())) fits.push_back({f.shape, f.rel_rms, f.ks});
  }
  std::vector<double> residuals;
  for (const Candidate& c : fits) residuals.push_back(c.rel_rms);
  const double cut = median_of(residuals);
  std::vector<double> lax, lay, f0;
  std::vector<std::vector<double>> ks(fitter.store.bands.size());
  double c2 = 0, s2 = 0;
  for (const Candidate& c : fits) {
    if (c.rel_rms > cut) continue;
    for (std::size_t b = 0; b < ks.size(); ++b) ks[b].push_back(c.ks[b]);
    lax.push_back(std::log(c.shape.alpha_x)), lay.push_back(std::log(c.shape.alpha_y)), f0.push_back(c.shape.f0);
    const double phi = ward_shape_phi(c.shape);
    c2 += std::cos(2 * phi), s2 += std::sin(2 * phi);
  }
  ClusterSeed seed;
  seed.shape.alpha_x = lax.empty() ? 0.1 : std::exp(median_of(lax));
  seed.shape.alpha_y = lay.empty() ? 0.1 : std::exp(median_of(lay));
  seed.shape.f0 = f0.empty() ? 0.04 : median_of(f0);
  seed.phi = 0.5 * std::atan2(s2, c2);
  seed.anisotropic = seed.shape.alpha_y > kAnisotropic * seed.shape.alpha_x;
  for (auto& k : ks) seed.ks.push_back(median_of(k));
  return seed;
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

}  // namespace

SvbrdfFitResult fit_svbrdf(const SampleStore& store, const SvbrdfFitOptions& options, const std::function<void(std::size_t, std::size_t)>& progress) {
  if (store.bands.empty()) throw InputError("SVBRDF fit: the sample store has no bands");
  const std::size_t texels = store.texels(), bands = store.bands.size();
  SvbrdfFitResult r;
  r.width = store.width, r.height = store.height, r.bands = bands;
  r.shape.assign(texels, WardShape{}), r.kd.assign(texels * bands, 0.0f), r.ks.assign(texels * bands, 0.0f);
  r.rel_rms.assign(texels, 0.0f), r.iterations.assign(texels, 0), r.flag.assign(texels, kTexelUnseen), r.cluster.assign(texels, -1);

  const std::uint16_t white = white_band(store);
  const PhotometricNormals ps = photometric_stereo(store, white);
  std::size_t dims = 0;
  const std::vector<float> features = texel_features(store, ps, white, dims);
  std::vector<std::uint8_t> valid(texels, 0);
  std::size_t valid_count = 0;
  for (std::size_t t = 0; t < texels; ++t) valid_count += valid[t] = ps.solved[t] && store.of(t).size() >= options.min_samples;
  if (valid_count == 0) throw InputError("SVBRDF fit: no texel has " + std::to_string(options.min_samples) + " samples and a photometric-stereo normal");
  const TexelClusters clusters = cluster_texels(features, dims, valid, std::min(options.clusters, valid_count));
  r.cluster = clusters.label;
  const std::size_t k = clusters.sizes.size();

  std::vector<std::vector<std::size_t>> members(k);
  for (std::size_t t = 0; t < texels; ++t)
    if (clusters.label[t] >= 0) members[static_cast<std::size_t>(clusters.label[t])].push_back(t);
  r.seeds.resize(k);
  parallel_for_dynamic(k, 1, [&](std::size_t b, std::size_t e) {
    TexelFitter fitter{store, options, {}, {}};
    for (std::size_t c = b; c < e; ++c) r.seeds[c] = seed_cluster(members[c], features, dims, ps, fitter);
  });

  // Per texel, in batches so progress can be drawn between them.
  const std::size_t batch = 4096;
  for (std::size_t begin = 0; begin < texels; begin += batch) {
    const std::size_t end = std::min(texels, begin + batch);
    parallel_for_dynamic(end - begin, 64, [&](std::size_t b, std::size_t e) {
      TexelFitter fitter{store, options, {}, {}};
      for (std::size_t t = begin + b; t < begin + e; ++t) {
        if (clusters.label[t] < 0) continue;
        const ClusterSeed& seed = r.seeds[static_cast<std::size_t>(clusters.label[t])];
        WardFitSettings set = options.ward;
        set.prior_weight = options.prior_weight, set.f0_prior_weight = options.f0_prior_weight, set.prior = seed.shape, set.prior_ks = seed.ks;
        const Eigen::Vector3d normal = ps.normal[t].cast<double>();
        const WardTexelFit f = fitter.best_fit(t, starts_of(seed, normal), set);
        if (!plausible(f, normal)) {
          r.flag[t] = kTexelFilled;
          continue;
        }
        r.flag[t] = kTexelFitted, r.shape[t] = f.shape, r.rel_rms[t] = static_cast<float>(f.rel_rms);
        r.iterations[t] = static_cast<std::uint16_t>(std::min(f.iterations, 65535));
        for (std::size_t band = 0; band < bands; ++band) r.kd[t * bands + band] = static_cast<float>(f.kd[band]), r.ks[t * bands + band] = static_cast<float>(f.ks[band]);
      }
    });
    if (progress) progress(end, texels);
  }

  // A texel far above its cluster's typical residual failed too; those and the implausible
  // ones take the cluster's lobe at their own normal, with kd, ks solved for it.
  for (std::size_t c = 0; c < k; ++c) {
    std::vector<double> v;
    for (std::size_t t : members[c])
      if (r.flag[t] == kTexelFitted) v.push_back(r.rel_rms[t]);
    r.seeds[c].rel_rms = median_of(v);
  }
  parallel_for(texels, [&](std::size_t b, std::size_t e) {
    TexelFitter fitter{store, options, {}, {}};
    for (std::size_t t = b; t < e; ++t) {
      if (clusters.label[t] < 0) continue;
      const ClusterSeed& seed = r.seeds[static_cast<std::size_t>(clusters.label[t])];
      if (r.flag[t] == kTexelFitted && r.rel_rms[t] <= 4 * seed.rel_rms + 0.02) continue;
      r.flag[t] = kTexelFilled;
      fitter.obs.assign(store.of(t), bands, options.ward.epsilon);
      const WardTexelFit f = evaluate_ward_shape(fitter.obs, starts_of(seed, ps.normal[t].cast<double>()).front(), options.ward, fitter.work);
      r.shape[t] = f.shape, r.rel_rms[t] = static_cast<float>(f.rel_rms), r.iterations[t] = 0;
      for (std::size_t band = 0; band < bands; ++band) r.kd[t * bands + band] = static_cast<float>(f.kd[band]), r.ks[t * bands + band] = static_cast<float>(f.ks[band]);
    }
  });
  return r;
}

}  // namespace spax
