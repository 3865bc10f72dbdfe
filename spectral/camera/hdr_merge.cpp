#include "spectral/camera/hdr_merge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

constexpr std::size_t kBlock = 256;  // pixels per block: the per-bracket state stays in L1

struct MergeConstants {
  float gain, saturated, read_var, dark_rate;
  float offset[kMaxBrackets], time[kMaxBrackets];
};

// For a pixel where some exposure clipped close to its expected value, the merge of the kept
// readings alone is biased (they are the ones that happened to fall below the clip). The censored
// (Tobit) likelihood fixes that: kept readings normal, clipped ones the normal tail above the
// clip level. Newton on the rate from `x`; the variances stay those of the first estimate.
void refine_censored(const LinearBracket* brackets, std::size_t count, const MergeConstants& c, std::size_t pixel, float& value,
                     float& variance) {
  const double x0 = std::max(static_cast<double>(value), 0.0);
  double e[kMaxBrackets], t[kMaxBrackets], v[kMaxBrackets];
  bool censored[kMaxBrackets], used[kMaxBrackets];
  bool seen_clip = false, informative = false;
  for (std::size_t i = 0; i < count; ++i) {
    const double z = brackets[i].dn[pixel];
    const double offset = brackets[i].dark_dn.empty() ? c.offset[i] : brackets[i].dark_dn[pixel];
    t[i] = c.time[i];
    v[i] = (x0 + c.dark_rate) * t[i] + c.read_var;
    censored[i] = z >= c.saturated;
    used[i] = censored[i] || (z > 0 && !seen_clip);
    e[i] = censored[i] ? (c.saturated - offset) * c.gain : (z - offset) * c.gain;  // clip level, or the reading
    if (censored[i] && (e[i] - x0 * t[i]) / std::sqrt(v[i]) > -4) informative = true;
    seen_clip = seen_clip || censored[i];
  }
  if (!informative) return;
  double x = x0, curvature = 0;
  for (int iteration = 0; iteration < 8; ++iteration) {  // Newton from the merged rate: 2–4 steps
    double slope = 0;
    curvature = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (!used[i]) continue;
      if (!censored[i]) {
        slope += t[i] * (e[i] - x * t[i]) / v[i], curvature += t[i] * t[i] / v[i];
        continue;
      }
      const double s = std::sqrt(v[i]), zc = (e[i] - x * t[i]) / s;
      // Inverse Mills ratio φ(z)/Q(z) with Q = erfc(z/√2)/2, stable in both tails.
      const double q = 0.5 * std::erfc(zc / std::sqrt(2.0));
      const double mills = q > 1e-300 ? std::exp(-0.5 * zc * zc) / std::sqrt(2 * M_PI) / q : zc;
      slope += t[i] / s * mills, curvature += (t[i] / s) * (t[i] / s) * mills * (mills - zc);
    }
    if (!(curvature > 0)) return;
    const double step = slope / curvature;
    x += step;
    if (std::abs(step) <= 1e-4 * std::max(std::abs(x), 1.0)) break;  // a hundredth of the noise or less
  }
  if (std::isfinite(x) && curvature > 0) value = static_cast<float>(x), variance = static_cast<float>(1.0 / curvature);
}

// Merges pixels [begin, begin + n) (n ≤ kBlock). Flat, branch-free loops over the block so the
// compiler vectorises them (masks as 0/1 floats); cloned for AVX2 where the CPU has it.
__attribute__((target_clones("avx2", "default")))
void merge_block(const LinearBracket* brackets, std::size_t count, const MergeConstants& c, std::size_t begin, std::size_t n,
                 float* value, float* variance, std::uint8_t* flags) {
  alignas(64) float e[kMaxBrackets][kBlock], ok[kMaxBrackets][kBlock];
  alignas(64) float sum_e[kBlock], sum_t[kBlock], clipped[kBlock], kept[kBlock], num[kBlock], den[kBlock], x0[kBlock];
  alignas(64) float val[kBlock], var[kBlock], clip_e[kBlock], clip_t[kBlock];
  for (std::size_t p = 0; p < n; ++p) sum_e[p] = 0, sum_t[p] = 0, clipped[p] = 0, kept[p] = 0, num[p] = 0, den[p] = 0, clip_e[p] = 0, clip_t[p] = 0;

  // Pass 1: which readings to keep (not clipped, not at the ADC floor, no shorter exposure
  // clipped), their electrons, and the Poisson ML estimate Σe/Σt.
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint16_t* dn = brackets[i].dn.data() + begin;
    const float t = c.time[i];
    if (brackets[i].dark_dn.empty()) {
      for (std::size_t p = 0; p < n; ++p) e[i][p] = (static_cast<float>(dn[p]) - c.offset[i]) * c.gain;
    } else {
      const float* dark = brackets[i].dark_dn.data() + begin;
      for (std::size_t p = 0; p < n; ++p) e[i][p] = (static_cast<float>(dn[p]) - dark[p]) * c.gain;
    }
    for (std::size_t p = 0; p < n; ++p) {
      const float z = dn[p];
      const float is_clipped = static_cast<float>(z >= c.saturated);
      const float good = static_cast<float>(z > 0.0f) * (1.0f - is_clipped) * (1.0f - clipped[p]);
      const float first_clip = is_clipped * (1.0f - clipped[p]);  // where the censoring starts
      clip_e[p] += first_clip * (e[i][p] + (c.saturated - z) * c.gain);
      clip_t[p] += first_clip * t;
      clipped[p] = std::max(clipped[p], is_clipped);
      ok[i][p] = good;
      kept[p] += good;
      sum_e[p] += good * e[i][p];
      sum_t[p] += good * t;
    }
  }
  // Pass 2: inverse-variance weights from the first estimate (clamped at 0 for the variance).
  for (std::size_t p = 0; p < n; ++p) x0[p] = std::max(sum_e[p] / std::max(sum_t[p], 1e-30f), 0.0f);
  for (std::size_t i = 0; i < count; ++i) {
    const float t = c.time[i], fixed = c.dark_rate * t + c.read_var;
    for (std::size_t p = 0; p < n; ++p) {
      const float w = ok[i][p] * t / (x0[p] * t + fixed);  // t / v_i for kept readings
      num[p] += w * e[i][p];
      den[p] += w * t;
    }
  }
  const float all = static_cast<float>(count);
  const std::uint16_t* first = brackets[0].dn.data() + begin;
  for (std::size_t p = 0; p < n; ++p) {
    // With nothing kept: the shortest exposure clipped, so report what it shows as a bound (or 0
    // at the ADC floor), with variance 1/0 = ∞.
    const float none = static_cast<float>(kept[p] == 0.0f);
    const float bound = clipped[p] * (e[0][p] + (c.saturated - static_cast<float>(first[p])) * c.gain) / c.time[0];
    val[p] = num[p] / std::max(den[p], 1e-30f) + none * bound;
    var[p] = 1.0f / den[p];
  }
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint8_t when_none = clipped[p] > 0.0f ? kHdrSaturated : kHdrDark, when_some = kept[p] == all ? 0 : kHdrDropped;
    flags[begin + p] = kept[p] > 0.0f ? when_some : when_none;
  }
  // The censored likelihood only matters where the first clipped exposure's expected electrons
  // lie within 4σ of its clip level (beyond, the tail term carries < 1e-4 of a reading's weight);
  // refine just those pixels.
  for (std::size_t p = 0; p < n; ++p) {
    const float d = clip_e[p] - val[p] * clip_t[p], v = (x0[p] + c.dark_rate) * clip_t[p] + c.read_var;
    clip_e[p] = kept[p] * clipped[p] * std::max(static_cast<float>(d > 0.0f), static_cast<float>(d * d < 16.0f * v));
  }
  for (std::size_t p = 0; p < n; ++p)
    if (clip_e[p] > 0.0f) refine_censored(brackets, count, c, begin + p, val[p], var[p]);
  std::copy(val, val + n, value + begin);
  std::copy(var, var + n, variance + begin);
}

MergeConstants constants_for(std::span<const LinearBracket> brackets, const SensorModel& s) {
  MergeConstants c{};
  c.gain = static_cast<float>(s.gain);
  c.saturated = static_cast<float>(saturation_dn(s));
  c.read_var = static_cast<float>(s.read_noise * s.read_noise + s.gain * s.gain / 12.0);
  c.dark_rate = static_cast<float>(s.dark_current);
  for (std::size_t i = 0; i < brackets.size(); ++i) {
    c.time[i] = static_cast<float>(brackets[i].exposure_s);
    const double level = brackets[i].dark_level_dn;
    c.offset[i] = static_cast<float>(std::isfinite(level) ? level : s.black_level + s.dark_current * brackets[i].exposure_s / s.gain);
  }
  return c;
}

}  // namespace

double saturation_dn(const SensorModel& s) {
  const double clip = std::min(s.max_dn(), s.black_level + s.full_well / s.gain);
  return clip - 4.0 * std::sqrt(s.read_noise * s.read_noise / (s.gain * s.gain) + 1.0 / 12.0);
}

void check_brackets(std::span<const LinearBracket> brackets, const std::vector<std::string>& names) {
  auto name = [&](std::size_t i) { return i < names.size() ? names[i] : "bracket " + std::to_string(i + 1); };
  if (brackets.empty()) throw InputError("HDR merge: no exposures");
  if (brackets.size() > kMaxBrackets)
    throw InputError("HDR merge: " + std::to_string(brackets.size()) + " exposures; at most " + std::to_string(kMaxBrackets));
  for (std::size_t i = 0; i < brackets.size(); ++i) {
    const LinearBracket& b = brackets[i];
    if (b.dn.size() != brackets[0].dn.size())
      throw InputError(name(i) + ": " + std::to_string(b.dn.size()) + " pixels, but " + name(0) + " has " + std::to_string(brackets[0].dn.size()));
    if (!b.dark_dn.empty() && b.dark_dn.size() != b.dn.size()) throw InputError(name(i) + ": its dark frame has a different size");
    if (!(b.exposure_s > 0 && std::isfinite(b.exposure_s))) throw InputError(name(i) + ": exposure time " + format_number(b.exposure_s) + " s must be positive");
    if (i > 0 && !(b.exposure_s > brackets[i - 1].exposure_s))
      throw InputError(name(i) + ": exposure " + format_number(b.exposure_s) + " s is not longer than " + name(i - 1) + "'s " +
                       format_number(brackets[i - 1].exposure_s) + " s; give brackets in increasing exposure");
  }
}

void merge_linear(std::span<const LinearBracket> brackets, const SensorModel& sensor, float* value, float* variance,
                  std::uint8_t* flags) {
  check_brackets(brackets);
  sensor.validate("HDR merge sensor");
  const MergeConstants c = constants_for(brackets, sensor);
  const std::size_t pixels = brackets[0].dn.size(), blocks = (pixels + kBlock - 1) / kBlock;
  parallel_for(blocks, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      const std::size_t begin = b * kBlock;
      merge_block(brackets.data(), brackets.size(), c, begin, std::min(kBlock, pixels - begin), value, variance, flags);
    }
  });
}

HdrImage merge_linear(std::span<const LinearBracket> brackets, const SensorModel& sensor) {
  check_brackets(brackets);
  HdrImage out;
  const std::size_t pixels = brackets[0].dn.size();
  out.value.resize(pixels), out.variance.resize(pixels), out.flags.resize(pixels);
  merge_linear(brackets, sensor, out.value.data(), out.variance.data(), out.flags.data());
  return out;
}

void merge_linear_reference(std::span<const LinearBracket> brackets, const SensorModel& s, float* value, float* variance,
                            std::uint8_t* flags) {
  check_brackets(brackets);
  const MergeConstants c = constants_for(brackets, s);
  const double saturated = saturation_dn(s);
  const double read_var = s.read_noise * s.read_noise + s.gain * s.gain / 12.0;
  const std::size_t count = brackets.size();
  for (std::size_t p = 0; p < brackets[0].dn.size(); ++p) {
    double e[kMaxBrackets];
    bool ok[kMaxBrackets];
    double sum_e = 0, sum_t = 0;
    bool any = false, all = true, clipped = false;
    for (std::size_t i = 0; i < count; ++i) {
      const double t = brackets[i].exposure_s, z = brackets[i].dn[p];
      const double dark = brackets[i].dark_dn.empty() ? c.offset[i] : brackets[i].dark_dn[p];
      e[i] = (z - dark) * s.gain;
      ok[i] = z < saturated && z > 0 && !clipped;
      clipped = clipped || z >= saturated;
      if (ok[i]) sum_e += e[i], sum_t += t, any = true;
      all = all && ok[i];
    }
    if (!any) {
      const double t = brackets[0].exposure_s;
      const double dark = brackets[0].dark_dn.empty() ? c.offset[0] : brackets[0].dark_dn[p];
      const bool clipped = brackets[0].dn[p] > 0;
      value[p] = clipped ? static_cast<float>((saturated - dark) * s.gain / t) : 0.0f;
      variance[p] = std::numeric_limits<float>::infinity();
      flags[p] = clipped ? kHdrSaturated : kHdrDark;
      continue;
    }
    const double x0 = std::max(sum_e / sum_t, 0.0);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (!ok[i]) continue;
      const double t = brackets[i].exposure_s, v = x0 * t + s.dark_current * t + read_var;
      num += t * e[i] / v, den += t * t / v;
    }
    value[p] = static_cast<float>(num / den);
    variance[p] = static_cast<float>(1.0 / den);
    flags[p] = all ? 0 : kHdrDropped;
    if (clipped) refine_censored(brackets.data(), count, c, p, value[p], variance[p]);
  }
}

}  // namespace spax
