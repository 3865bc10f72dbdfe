#include "fit/btf/dfmf_compress.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {

DfmfCompression compress_dfmf(const BtfSource& src, const DfmfOptions& options) {
  const std::size_t rows = src.views.size() * src.lights.size(), n = src.channel_names.size(), texels = src.width * src.height;
  if (rows == 0 || n == 0 || texels == 0) throw InputError("DFMF: the BTF has no directions, channels or texels");
  DfmfCompression out;
  out.btf.width = src.width, out.btf.height = src.height, out.btf.views = src.views, out.btf.lights = src.lights;
  out.btf.colour_model = src.colour_model, out.btf.channel_names = src.channel_names;
  std::vector<float> raw;
  ColumnBlocks a;
  a.rows = rows, a.cols = texels, a.block = src.block, a.matrices = n, a.share = options.share;
  std::set<std::size_t> firsts;  // the blocks this rank reads in a pass (all of them but under RankShare)
  a.read = [&](std::size_t first, std::size_t count, std::vector<Eigen::MatrixXf>& blocks) {
    ++out.passes, firsts.insert(first);
    src.read(first, count, raw);
    if (raw.size() != count * rows * n) throw InputError("DFMF: a block of " + std::to_string(count) + " texels read " + std::to_string(raw.size()) + " values");
    for (Eigen::MatrixXf& b : blocks) b.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(count));
    parallel_for(count, [&](std::size_t begin, std::size_t end) {
      std::vector<float*> columns(n);
      for (std::size_t t = begin; t < end; ++t) {
        for (std::size_t c = 0; c < n; ++c) columns[c] = blocks[c].col(static_cast<Eigen::Index>(t)).data();
        const std::size_t bad = decorrelate_rows(src.colour_model, &raw[t * rows * n], rows, n, columns.data());
        if (bad < rows) throw InputError("DFMF: texel " + std::to_string(first + t) + ", direction pair " + std::to_string(bad) + " is not finite");
      }
    });
  };
  std::vector<TruncatedSvd> svds = randomized_svd(a, options.components, options.svd);
  out.passes /= std::max<std::size_t>(firsts.size(), 1);
  for (TruncatedSvd& svd : svds) {
    std::size_t k = static_cast<std::size_t>(svd.S.size());
    double error = svd.rel_error;
    if (options.error_target > 0)
      for (std::size_t j = 0; j < k; ++j)
        if (svd.error_by_rank[j] <= options.error_target) {
          k = j + 1, error = svd.error_by_rank[j];
          break;
        }
    DfmfChannel f;
    f.S = svd.S.head(static_cast<Eigen::Index>(k)), f.U = svd.U.leftCols(static_cast<Eigen::Index>(k)), f.SxV = svd.SxV.leftCols(static_cast<Eigen::Index>(k));
    out.btf.channels.push_back(std::move(f));
    out.channel_error.push_back(error);
    out.error_by_components.push_back(std::move(svd.error_by_rank));
  }
  return out;
}

}  // namespace spax
