#include "render/material/btf_dfmf.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "spectral/error.hpp"

namespace spax {

void decorrelate(int model, const float* v, std::size_t n, float* c) {
  if (model == kColourModelNone) return static_cast<void>(std::copy(v, v + n, c));
  if (model == kColourModelLogChannels) {
    for (std::size_t i = 0; i < n; ++i) c[i] = static_cast<float>(std::log(std::max(static_cast<double>(v[i]), 0.0) + kBtfEpsilon));
    return;
  }
  if (model == kColourModelLogYuv) {
    if (n != 3) throw InputError("colour model 11 (YUV) needs 3 channels, not " + std::to_string(n));
    const double y = 0.299 * v[0] + 0.587 * v[1] + 0.114 * v[2];
    const double u = -0.14713 * v[0] - 0.28886 * v[1] + 0.436 * v[2], w = 0.615 * v[0] - 0.51499 * v[1] - 0.10001 * v[2];
    const double d = std::max(y, 0.0) + kBtfEpsilon;
    c[0] = static_cast<float>(std::log(d)), c[1] = static_cast<float>(u / d), c[2] = static_cast<float>(w / d);
    return;
  }
  if (model != spectral_colour_model(n)) throw InputError("colour model " + std::to_string(model) + " does not take " + std::to_string(n) + " channels");
  // In single precision, one division: this runs for every sample of every pass of a scan.
  float sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += v[i];
  const float d = std::max(sum, 0.0f) + static_cast<float>(kBtfEpsilon), inverse = 1.0f / d;
  c[0] = std::log(d);
  for (std::size_t i = 0; i + 1 < n; ++i) c[i + 1] = v[i] * inverse;
}

std::size_t decorrelate_rows(int model, const float* values, std::size_t rows, std::size_t n, float* const* columns) {
  auto finite = [n](const float* v) { return std::all_of(v, v + n, [](float x) { return std::isfinite(x); }); };
  if (model != spectral_colour_model(n) || n < 2) {  // the general path, one sample at a time
    std::vector<float> c(n);
    for (std::size_t r = 0; r < rows; ++r) {
      const float* v = values + r * n;
      if (!finite(v)) return r;
      decorrelate(model, v, n, c.data());
      for (std::size_t i = 0; i < n; ++i) columns[i][r] = c[i];
    }
    return rows;
  }
  // The spectral model (as decorrelate) in chunks of samples, each step a loop over the chunk
  // that vectorises: this runs for every sample of every pass of a scan.
  const float epsilon = static_cast<float>(kBtfEpsilon);
  constexpr std::size_t kChunk = 256;
  Eigen::Array<float, kChunk, 1> sum, inverse;
  for (std::size_t r0 = 0; r0 < rows; r0 += kChunk) {
    const std::size_t m = std::min(kChunk, rows - r0);
    const float* v = values + r0 * n;
    for (std::size_t r = 0; r < m; ++r) {
      float s = 0;
      for (std::size_t i = 0; i < n; ++i) s += v[r * n + i];
      sum(static_cast<Eigen::Index>(r)) = s;
    }
    for (std::size_t r = 0; r < m; ++r)
      if (!std::isfinite(sum(static_cast<Eigen::Index>(r))) && !finite(v + r * n)) return r0 + r;
    auto d = sum.head(static_cast<Eigen::Index>(m)).max(0.0f) + epsilon;
    Eigen::Map<Eigen::ArrayXf>(columns[0] + r0, static_cast<Eigen::Index>(m)) = d.log();
    inverse.head(static_cast<Eigen::Index>(m)) = d.inverse();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      float* out = columns[i + 1] + r0;
      for (std::size_t r = 0; r < m; ++r) out[r] = v[r * n + i] * inverse(static_cast<Eigen::Index>(r));
    }
  }
  return rows;
}

void recorrelate(int model, const float* c, std::size_t n, float* v) {
  if (model == kColourModelNone) return static_cast<void>(std::copy(c, c + n, v));
  if (model == kColourModelLogChannels) {
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<float>(std::exp(static_cast<double>(c[i])) - kBtfEpsilon);
    return;
  }
  if (model == kColourModelLogYuv) {
    const double d = std::exp(static_cast<double>(c[0])), y = d - kBtfEpsilon, u = c[1] * d, w = c[2] * d;
    v[0] = static_cast<float>(y + 1.13983 * w), v[1] = static_cast<float>(y - 0.39465 * u - 0.58060 * w), v[2] = static_cast<float>(y + 2.03211 * u);
    return;
  }
  const double d = std::exp(static_cast<double>(c[0]));
  double rest = d - kBtfEpsilon;
  for (std::size_t i = 0; i + 1 < n; ++i) v[i] = static_cast<float>(c[i + 1] * d), rest -= v[i];
  v[n - 1] = static_cast<float>(rest);
}

void DfmfBtf::decode(std::size_t t, std::size_t v, std::size_t l, float* out) const {
  const std::size_t row = v * lights.size() + l, n = channels.size();
  float c[64];
  std::vector<float> big;
  float* ch = c;
  if (n > 64) big.resize(n), ch = big.data();
  for (std::size_t i = 0; i < n; ++i) ch[i] = channels[i].U.row(static_cast<Eigen::Index>(row)).dot(channels[i].SxV.row(static_cast<Eigen::Index>(t)));
  recorrelate(colour_model, ch, n, out);
}

double truncated_decode_error(const DfmfBtf& btf, std::size_t components) {
  const std::size_t n = btf.channels.size(), texels = btf.texels(), rows = btf.rows();
  const std::size_t t_step = std::max<std::size_t>(1, texels / 256), r_step = std::max<std::size_t>(1, rows / 256);
  std::vector<float> full_c(n), kept_c(n), full(n), kept(n);
  double error = 0, total = 0;
  for (std::size_t t = 0; t < texels; t += t_step)
    for (std::size_t r = 0; r < rows; r += r_step) {
      for (std::size_t i = 0; i < n; ++i) {
        const DfmfChannel& f = btf.channels[i];
        const auto k = std::min<Eigen::Index>(f.S.size(), static_cast<Eigen::Index>(components));
        const auto u = f.U.row(static_cast<Eigen::Index>(r)), v = f.SxV.row(static_cast<Eigen::Index>(t));
        kept_c[i] = u.head(k).dot(v.head(k));
        full_c[i] = kept_c[i] + u.tail(f.S.size() - k).dot(v.tail(f.S.size() - k));
      }
      recorrelate(btf.colour_model, full_c.data(), n, full.data());
      recorrelate(btf.colour_model, kept_c.data(), n, kept.data());
      for (std::size_t i = 0; i < n; ++i) error += double(kept[i] - full[i]) * (kept[i] - full[i]), total += double(full[i]) * full[i];
    }
  return total > 0 ? std::sqrt(error / total) : 0.0;
}

void DfmfBtf::validate(const std::string& where) const {
  if (width == 0 || height == 0 || views.empty() || lights.empty()) throw InputError(where + ": a BTF needs texels, views and lights");
  if (channels.size() != channel_names.size() || channels.empty()) throw InputError(where + ": " + std::to_string(channels.size()) + " factorised channels for " +
                                                                                    std::to_string(channel_names.size()) + " channel names");
  if ((colour_model == kColourModelLogYuv && channels.size() != 3) ||
      (colour_model != kColourModelLogYuv && colour_model != kColourModelNone && colour_model != kColourModelLogChannels && colour_model != spectral_colour_model(channels.size())))
    throw InputError(where + ": colour model " + std::to_string(colour_model) + " for " + std::to_string(channels.size()) + " channels is not one spax reads");
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const DfmfChannel& f = channels[c];
    const auto k = f.S.size();
    if (f.U.rows() != static_cast<Eigen::Index>(rows()) || f.U.cols() != k || f.SxV.rows() != static_cast<Eigen::Index>(texels()) || f.SxV.cols() != k)
      throw InputError(where + ": channel " + std::to_string(c) + "'s factors are " + std::to_string(f.U.rows()) + "×" + std::to_string(f.U.cols()) + " and " +
                       std::to_string(f.SxV.rows()) + "×" + std::to_string(f.SxV.cols()) + ", not " + std::to_string(rows()) + "×k and " +
                       std::to_string(texels()) + "×k (k = " + std::to_string(k) + ")");
    if (!f.S.allFinite() || !f.U.allFinite() || !f.SxV.allFinite()) throw InputError(where + ": channel " + std::to_string(c) + " has values that are not finite");
  }
}

}  // namespace spax
