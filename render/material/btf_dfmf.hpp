// A BTF as Bonn's DFMF (decorrelated full matrix factorisation, Schwartz et al. 2011, UBO2014):
// per texel and pair of view and light directions, RGB or N spectral bands, decorrelated into as
// many channels, each channel a matrix of (view · nL + light) × texel factorised as U · SxVᵀ.
// Colour models: 11 (UBO2014: BT.601 YUV as ln(Y + ε), U / (Y + ε), V / (Y + ε)); for N bands,
// spax's 1000 + N: ln(Σ + ε) and band_i / (Σ + ε) for the first N − 1 bands, the last band being
// what the sum leaves. ε = 1e-5 (REFERENCE.md §6).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/material/btf_sampling.hpp"

namespace spax {

struct DfmfChannel {
  Eigen::VectorXf S;    // k
  Eigen::MatrixXf U;    // (nV · nL) × k
  Eigen::MatrixXf SxV;  // (width · height) × k
};

constexpr int kColourModelNone = 0;    // the channels are the values
constexpr int kColourModelLogYuv = 11;
// spax-internal, never written: per channel exp(c) − ε (Bonn FMF files with dynamic-range reduction).
constexpr int kColourModelLogChannels = -1;
constexpr double kBtfEpsilon = 1e-5;
inline int spectral_colour_model(std::size_t bands) { return 1000 + static_cast<int>(bands); }

struct DfmfBtf {
  std::size_t width = 0, height = 0;
  std::vector<BtfDirection> views, lights;  // the same lights for every view
  int colour_model = kColourModelLogYuv;
  std::vector<std::string> channel_names;   // R, G, B, or wavelengths in nm
  std::vector<DfmfChannel> channels;        // decorrelated, one per name
  float ppmm = 1;                           // texels per mm
  bool cosine_in_data = false;              // values include cos θ of the light direction
  std::string xml;                          // the file's XML metadata (spax keeps its spectral basis there)

  std::size_t rows() const { return views.size() * lights.size(); }
  std::size_t texels() const { return width * height; }
  // The decoded values (channel_names.size() of them) of texel t, view v, light l.
  void decode(std::size_t t, std::size_t v, std::size_t l, float* out) const;
  // InputError naming the problem if sizes disagree or a factor is not finite.
  void validate(const std::string& where) const;
};

// What keeping only the first `components` of each channel's factors (the largest singular
// values) costs: the relative RMS of the decoded values, √(Σ (v_k − v)² / Σ v²), over a grid of
// up to 256 texels × 256 direction pairs spread evenly over the BTF.
double truncated_decode_error(const DfmfBtf& btf, std::size_t components);

// Decorrelation of one sample (RGB or N bands) into the model's channels, and back.
void decorrelate(int colour_model, const float* values, std::size_t n, float* channels);
void recorrelate(int colour_model, const float* channels, std::size_t n, float* values);
// `rows` samples (values: rows × n, a sample's n side by side) decorrelated into n channel
// columns: channel c of sample r goes to columns[c][r]. Returns the first sample with a value that
// is not finite (rows when there is none); the samples before it are written.
std::size_t decorrelate_rows(int colour_model, const float* values, std::size_t rows, std::size_t n, float* const* columns);

}  // namespace spax
