#include "fit/btf/btf_resample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "spectral/parallel.hpp"

namespace spax {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Samples of one band seen from one view, as arrays.
struct SampleSet {
  std::vector<Eigen::Vector3f> directions;
  std::vector<float> values, confidence;
  bool empty() const { return values.empty(); }
};

// Shepard's method at every query direction (rows of `queries`, unit vectors) from samples at
// `directions`: each query's normalised weights over the samples, its kernel weight, and its
// confidence (the mean sample confidence under the kernel times the coverage by the nearest
// sample). It depends on the directions and confidences only, so bands sampled alike share it.
struct ShepardKernel {
  RowMatrix weights;  // queries × samples; a row sums to 1, or is 0 where no sample reaches
  Eigen::VectorXf weight, confidence;
};

// Estimates from one kernel and the samples' values.
struct Estimates {
  Eigen::VectorXf value, weight, confidence;
};

// The smallest and the (k + 1)-th smallest of d[0 … n), k < n: a running insertion for the
// few neighbours a bandwidth takes (one pass, no copy), nth_element beyond.
template <typename T>
std::pair<T, T> nearest_and_kth(const T* d, std::size_t n, std::size_t k, std::vector<T>& scratch) {
  constexpr std::size_t kFew = 8;
  if (k >= kFew) {
    scratch.assign(d, d + n);
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end());
    return {*std::min_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k) + 1), scratch[k]};
  }
  T best[kFew];
  std::fill(best, best + k + 1, std::numeric_limits<T>::infinity());
  for (std::size_t s = 0; s < n; ++s) {
    const T x = d[s];
    if (!(x < best[k])) continue;
    std::size_t i = k;
    for (; i > 0 && best[i - 1] > x; --i) best[i] = best[i - 1];
    best[i] = x;
  }
  return {best[0], best[k]};
}

ShepardKernel shepard_kernel(const std::vector<Eigen::Vector3f>& directions, const std::vector<float>& confidence, const RowMatrix& queries,
                             const BtfResampleOptions& o, std::vector<float>& scratch) {
  const auto Q = queries.rows(), S = static_cast<Eigen::Index>(directions.size());
  ShepardKernel kernel;
  kernel.weights = RowMatrix::Zero(Q, S);
  kernel.weight = kernel.confidence = Eigen::VectorXf::Zero(Q);
  if (S == 0) return kernel;
  RowMatrix dirs(S, 3);
  for (Eigen::Index s = 0; s < S; ++s) dirs.row(s) = directions[static_cast<std::size_t>(s)].transpose();
  // Squared chordal distances of unit vectors: 2 − 2 cos; a query's distances side by side.
  const RowMatrix d2 = (2.0f - 2.0f * (queries * dirs.transpose()).array()).max(0.0f).matrix();
  const Eigen::Map<const Eigen::ArrayXf> conf(confidence.data(), S);
  const std::size_t k = std::min<std::size_t>(o.neighbours, static_cast<std::size_t>(S)) - 1;
  const float coverage = static_cast<float>(-0.5 / (o.coverage_scale * o.coverage_scale));
  Eigen::ArrayXf w(S);
  for (Eigen::Index q = 0; q < Q; ++q) {
    const auto [nearest, kth] = nearest_and_kth(d2.row(q).data(), static_cast<std::size_t>(S), k, scratch);
    const double sigma = std::max(o.min_bandwidth, o.bandwidth_scale * std::sqrt(static_cast<double>(kth)));
    w = (Eigen::Map<const Eigen::ArrayXf>(d2.row(q).data(), S) * static_cast<float>(-0.5 / (sigma * sigma))).exp();
    const float w_sum = w.sum();
    w *= conf;
    const float wc_sum = w.sum();
    if (!(wc_sum > 0)) continue;
    kernel.weights.row(q) = (w / wc_sum).matrix().transpose();
    kernel.weight(q) = wc_sum;
    kernel.confidence(q) = wc_sum / w_sum * std::exp(coverage * nearest);
  }
  return kernel;
}

Estimates estimate(const ShepardKernel& kernel, const std::vector<float>& values) {
  return {kernel.weights * Eigen::Map<const Eigen::VectorXf>(values.data(), static_cast<Eigen::Index>(values.size())), kernel.weight, kernel.confidence};
}

Estimates shepard(const SampleSet& samples, const RowMatrix& queries, const BtfResampleOptions& o, std::vector<float>& scratch) {
  return estimate(shepard_kernel(samples.directions, samples.confidence, queries, o, scratch), samples.values);
}

float grazing(double cosine, const BtfResampleOptions& o) {
  return static_cast<float>(std::clamp((cosine - o.grazing_zero) / (o.grazing_full - o.grazing_zero), 0.0, 1.0));
}

}  // namespace

BtfResampler::BtfResampler(const SampleStore& store, const Heightfield& surface, std::size_t store_row, std::vector<BtfDirection> views,
                           std::vector<BtfDirection> lights, const BtfResampleOptions& options)
    : store_(store), surface_(surface), store_row_(store_row), options_(options), white_(white_band(store.bands)) {
  for (const BtfDirection& d : views) views_.push_back(direction_vector(d));
  for (const BtfDirection& d : lights) lights_.push_back(direction_vector(d));
}

void BtfResampler::resample(std::size_t first, std::size_t count, ResampledBlock& out) const {
  const std::size_t rows = this->rows(), nb = store_.bands.size();
  out.texels = count, out.rows = rows, out.bands = nb;
  out.values.resize(count * rows * nb), out.confidence.resize(count * rows);
  parallel_for_dynamic(count, 4, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) resample_texel(first + i, &out.values[i * rows * nb], &out.confidence[i * rows]);
  });
}

void BtfResampler::resample_texel(std::size_t t, float* values, float* confidence) const {
  const std::size_t nb = store_.bands.size(), nV = views_.size(), nL = lights_.size();
  const std::size_t x = t % store_.width, y = store_row_ + t / store_.width;
  const LocalFrame frame = LocalFrame::from_normal(surface_.normal_at(static_cast<double>(x), static_cast<double>(y)));

  // The texel's samples grouped by view (the same ωo within 1e-3), per band.
  struct View {
    Eigen::Vector3f wo;
    std::vector<SampleSet> bands;
  };
  std::vector<View> groups;
  for (const Sample& s : store_.of(t)) {
    const Vec3 wi = frame.to_local(s.wi.cast<double>()), wo = frame.to_local(s.wo.cast<double>());
    const float c = grazing(wi.z(), options_) * grazing(wo.z(), options_);
    if (c <= 0 || !(s.weight > 0)) continue;
    const Eigen::Vector3f wof = wo.cast<float>();
    auto g = std::find_if(groups.begin(), groups.end(), [&](const View& v) { return (v.wo - wof).squaredNorm() < 1e-6f; });
    if (g == groups.end()) groups.push_back({wof, std::vector<SampleSet>(nb)}), g = groups.end() - 1;
    SampleSet& set = g->bands[s.band];
    set.directions.push_back(wi.cast<float>()), set.values.push_back(static_cast<float>(s.value / wi.z())), set.confidence.push_back(c);
  }
  const auto G = static_cast<Eigen::Index>(groups.size());
  if (G == 0) {  // never seen: nothing known, nothing trusted (every pair is written below otherwise)
    std::fill(values, values + nV * nL * nb, 0.0f);
    std::fill(confidence, confidence + nV * nL, 0.0f);
    return;
  }

  RowMatrix lights(static_cast<Eigen::Index>(nL), 3);
  for (std::size_t l = 0; l < nL; ++l) lights.row(static_cast<Eigen::Index>(l)) = lights_[l].cast<float>().transpose();
  // Within each view, over its lights, for every sampled light: the reference band's estimate
  // and confidence, and each other band's ratio to it (and whether it has one), stored per view
  // as the columns [C·V, C, C·ratio_b…, C·has_b…] that the pass over views sums. A column holds
  // all lights side by side, so that pass is one long SIMD loop per contributing view.
  const std::size_t cols = 2 + 2 * nb;
  std::vector<float> per_light(static_cast<std::size_t>(G) * cols * nL, 0.0f);
  auto column = [&](Eigen::Index g, std::size_t c) { return &per_light[(static_cast<std::size_t>(g) * cols + c) * nL]; };
  std::vector<float> scratch;
  std::vector<double> ratio_sum(nb, 0.0), ratio_count(nb, 0.0);
  for (Eigen::Index g = 0; g < G; ++g) {
    const SampleSet& ref = groups[static_cast<std::size_t>(g)].bands[white_];
    const Estimates white = shepard(ref, lights, options_, scratch);
    for (std::size_t l = 0; l < nL; ++l) {
      const auto L = static_cast<Eigen::Index>(l);
      column(g, 0)[l] = white.confidence(L) * white.value(L), column(g, 1)[l] = white.confidence(L);
    }
    // The filter bands of a view are usually lit alike (the same LEDs through every filter): the
    // reference at their samples and the ratio kernel are computed once per such set.
    struct SharedKernel {
      const SampleSet* set;
      Eigen::VectorXf reference;          // the reference band's estimate at the set's samples
      std::vector<std::size_t> kept;      // samples where the reference is positive
      ShepardKernel ratio;                // over the kept samples, at every light
    };
    std::vector<SharedKernel> shared;
    std::vector<float> ratios;
    for (std::size_t b = 0; b < nb; ++b) {
      const SampleSet& band = groups[static_cast<std::size_t>(g)].bands[b];
      if (b == white_ || band.empty()) continue;
      auto kernel = std::find_if(shared.begin(), shared.end(),
                                 [&](const SharedKernel& k) { return k.set->directions == band.directions && k.set->confidence == band.confidence; });
      if (kernel == shared.end()) {
        RowMatrix at(static_cast<Eigen::Index>(band.values.size()), 3);
        for (std::size_t s = 0; s < band.values.size(); ++s) at.row(static_cast<Eigen::Index>(s)) = band.directions[s].transpose();
        SharedKernel k{&band, shepard(ref, at, options_, scratch).value, {}, {}};
        std::vector<Eigen::Vector3f> directions;
        std::vector<float> confidences;
        for (std::size_t s = 0; s < band.values.size(); ++s)
          if (k.reference(static_cast<Eigen::Index>(s)) > 1e-6f) k.kept.push_back(s), directions.push_back(band.directions[s]), confidences.push_back(band.confidence[s]);
        k.ratio = shepard_kernel(directions, confidences, lights, options_, scratch);
        shared.push_back(std::move(k)), kernel = shared.end() - 1;
      }
      if (kernel->kept.empty()) continue;
      ratios.clear();
      for (std::size_t s : kernel->kept) {
        const float r = band.values[s] / kernel->reference(static_cast<Eigen::Index>(s));
        ratios.push_back(r), ratio_sum[b] += r, ++ratio_count[b];
      }
      const Estimates q = estimate(kernel->ratio, ratios);
      for (std::size_t l = 0; l < nL; ++l) {
        const auto L = static_cast<Eigen::Index>(l);
        if (q.weight(L) <= 0) continue;
        const float c = std::max(white.confidence(L), 1e-6f);
        column(g, 2 + b)[l] = c * q.value(L), column(g, 2 + nb + b)[l] = c;
      }
    }
  }
  std::vector<float> mean_ratio(nb, 0.0f);
  for (std::size_t b = 0; b < nb; ++b) mean_ratio[b] = ratio_count[b] > 0 ? static_cast<float>(ratio_sum[b] / ratio_count[b]) : 0.0f;

  // Over the views: Gaussian weights in ωo, their width from the views' density, truncated where
  // a view's weight is below 1e-4 of the largest (beyond about 4σ).
  std::vector<double> gd2(static_cast<std::size_t>(G)), view_scratch;
  std::vector<std::pair<std::size_t, float>> contributors;
  std::vector<float> sums(cols * nL);
  for (std::size_t v = 0; v < nV; ++v) {
    for (Eigen::Index g = 0; g < G; ++g) gd2[static_cast<std::size_t>(g)] = (groups[static_cast<std::size_t>(g)].wo.cast<double>() - views_[v]).squaredNorm();
    const std::size_t k = std::min<std::size_t>(options_.neighbours, static_cast<std::size_t>(G)) - 1;
    const auto [nearest2, kth2] = nearest_and_kth(gd2.data(), gd2.size(), k, view_scratch);
    const double sigma = std::max(options_.min_bandwidth, options_.bandwidth_scale * std::sqrt(kth2));
    const float coverage = static_cast<float>(std::exp(-0.5 * nearest2 / (options_.coverage_scale * options_.coverage_scale)));
    double kernel_sum = 0;
    contributors.clear();
    for (std::size_t g = 0; g < static_cast<std::size_t>(G); ++g) {
      const double w = std::exp(-0.5 * (gd2[g] - nearest2) / (sigma * sigma));  // relative to the nearest view's
      kernel_sum += w;
      if (w > 1e-4) contributors.emplace_back(g, static_cast<float>(w));
    }
    // Two contributing views per sweep over the columns (the nearest always contributes): half
    // the loads and stores of sums of one view at a time.
    const std::size_t n = cols * nL;
    auto view_columns = [&](std::size_t i) { return &per_light[contributors[i].first * n]; };
    {
      const float* p = view_columns(0);
      const float w = contributors[0].second;
      for (std::size_t i = 0; i < n; ++i) sums[i] = w * p[i];
    }
    for (std::size_t c = 1; c < contributors.size(); c += 2) {
      const float* p = view_columns(c);
      const float w = contributors[c].second;
      if (c + 1 == contributors.size()) {
        for (std::size_t i = 0; i < n; ++i) sums[i] += w * p[i];
        break;
      }
      const float* p2 = view_columns(c + 1);
      const float w2 = contributors[c + 1].second;
      for (std::size_t i = 0; i < n; ++i) sums[i] += w * p[i] + w2 * p2[i];
    }
    const float* s_value = &sums[0];
    const float* s_weight = &sums[nL];
    for (std::size_t l = 0; l < nL; ++l) {
      const std::size_t row = v * nL + l;
      const float white = s_weight[l] > 0 ? s_value[l] / s_weight[l] : 0.0f;
      confidence[row] = static_cast<float>(s_weight[l] / kernel_sum) * coverage;
      float* out = values + row * nb;
      for (std::size_t b = 0; b < nb; ++b) {
        const float ratio_weight = sums[(2 + nb + b) * nL + l];
        const float ratio = b == white_ ? 1.0f : ratio_weight > 0 ? sums[(2 + b) * nL + l] / ratio_weight : mean_ratio[b];
        out[b] = std::max(0.0f, white * ratio);
      }
    }
  }
}

}  // namespace spax
