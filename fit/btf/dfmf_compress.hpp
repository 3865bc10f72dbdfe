// DFMF compression of a BTF that is read in blocks of texels and never held whole: each sample
// decorrelated by the colour model (render/material/btf_dfmf.hpp), then each channel's (view·light) ×
// texel matrix factorised by the streamed randomized SVD (fit/btf/randomized_svd.hpp), all channels in
// lockstep (each pass reads the source once), with a fixed number of components or the fewest
// that reach an error target.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "fit/btf/randomized_svd.hpp"
#include "render/material/btf_dfmf.hpp"

namespace spax {

struct BtfSource {
  std::size_t width = 0, height = 0, block = 1024;  // block: texels per read
  std::vector<BtfDirection> views, lights;
  std::vector<std::string> channel_names;
  int colour_model = kColourModelLogYuv;
  // values for texels first … first + count − 1: ((t − first) · rows + v · nL + l) · channels + c.
  std::function<void(std::size_t first, std::size_t count, std::vector<float>& values)> read;
};

struct DfmfOptions {
  std::size_t components = 16;  // per channel, at most
  double error_target = 0;      // > 0: per channel, the fewest components whose relative error (of the decorrelated channel) is at most this
  RandomizedSvdOptions svd;
  RankShare share;  // MPI ranks sharing the SVD's passes by groups of texel columns (randomized_svd)
};

struct DfmfCompression {
  DfmfBtf btf;
  std::vector<double> channel_error;  // relative Frobenius error of each decorrelated channel
  // Per channel, the error with 1, 2, … components (up to the components asked for).
  std::vector<std::vector<double>> error_by_components;
  std::size_t passes = 0;  // reads of the whole source
};

DfmfCompression compress_dfmf(const BtfSource& source, const DfmfOptions& options = {});

}  // namespace spax
