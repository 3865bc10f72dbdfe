#include "fit/btf/btf_scan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "fit/svbrdf/texel_maps.hpp"
#include "spectral/bytes.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"
#include "spectral/spectral_reconstruction.hpp"

namespace spax {
namespace {

std::string band_channel_name(const SampleBand& b) {
  if (b.filter.empty()) return b.light_kind;
  return std::to_string(static_cast<int>(std::lround(b.centre_nm)));
}

// The hole-filling basis's training set: the best-covered `count` of 2 × count seen texels spread
// over the raster, resampled; only the reference band (all the basis learns from) is kept, and
// candidates are resampled a few at a time, so the whole set of candidates is never held.
ResampledBlock best_covered(const BtfResampler& resampler, const SampleStore& store, std::size_t reference, std::size_t count) {
  std::vector<std::size_t> seen;
  for (std::size_t t = 0; t < store.texels(); ++t)
    if (store.offsets[t + 1] > store.offsets[t]) seen.push_back(t);
  if (seen.empty()) throw InputError("BTF: no texel has samples");
  const std::size_t rows = resampler.rows(), nb = store.bands.size(), candidates = std::min(seen.size(), 2 * count);
  const std::size_t chunk = 16;
  std::vector<float> values(chunk * rows * nb), reference_values(candidates * rows), confidence(candidates * rows);
  for (std::size_t first = 0; first < candidates; first += chunk) {
    const std::size_t n = std::min(chunk, candidates - first);
    parallel_for_dynamic(n, 1, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        const std::size_t c = first + i;
        resampler.resample_texel(seen[c * seen.size() / candidates], &values[i * rows * nb], &confidence[c * rows]);
        for (std::size_t r = 0; r < rows; ++r) reference_values[c * rows + r] = values[(i * rows + r) * nb + reference];
      }
    });
  }
  std::vector<std::pair<double, std::size_t>> coverage;
  for (std::size_t c = 0; c < candidates; ++c) coverage.emplace_back(-std::accumulate(&confidence[c * rows], &confidence[(c + 1) * rows], 0.0), c);
  std::sort(coverage.begin(), coverage.end());
  ResampledBlock best;
  best.texels = std::max<std::size_t>(1, candidates / 2), best.rows = rows, best.bands = 1;
  best.values.reserve(best.texels * rows), best.confidence.reserve(best.texels * rows);
  for (std::size_t j = 0; j < best.texels; ++j) {
    const std::size_t c = coverage[j].second;
    best.values.insert(best.values.end(), &reference_values[c * rows], &reference_values[(c + 1) * rows]);
    best.confidence.insert(best.confidence.end(), &confidence[c * rows], &confidence[(c + 1) * rows]);
  }
  return best;
}

}  // namespace

BtfScanResult scan_btf(const SampleStore& store, const Heightfield& surface, const BtfScanOptions& o, const std::function<void(double)>& progress) {
  const std::size_t texels = store.texels();
  if (texels == 0 || store.bands.empty()) throw InputError("BTF: the sample store has no texels or bands");
  const std::vector<BtfDirection> directions = ring_directions(o.sampling);
  const BtfResampler resampler(store, surface, 0, directions, directions, o.resample);
  BtfScanResult result;
  const std::size_t rows = resampler.rows();
  result.texel_directions = texels * rows;

  std::optional<BtfHoleFiller> filler;
  if (o.hole_fill) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t reference = white_band(store.bands);
    filler.emplace(best_covered(resampler, store, reference, o.training_texels), reference, o.fill);
    result.fill_training_error = filler->training_error();
    result.training_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  BtfSource source;
  source.width = store.width, source.height = store.height, source.block = o.block_texels;
  source.views = source.lights = directions;
  for (const SampleBand& b : store.bands) source.channel_names.push_back(band_channel_name(b));
  source.colour_model = spectral_colour_model(store.bands.size());
  ResampledBlock block;
  // Per block, its seen texels' mean confidence before filling, summed (the first time it is
  // read), and how many: added up in block order at the end, whichever rank read it.
  const std::size_t blocks = (texels + o.block_texels - 1) / o.block_texels;
  std::vector<double> confidence_sum(blocks, 0.0), confidence_texels(blocks, 0.0);
  std::vector<char> counted(blocks, 0);
  std::size_t reads = 0;
  const double total_reads = static_cast<double>(blocks) * (o.dfmf.svd.power_iterations + 2) / static_cast<double>(std::max<std::size_t>(o.dfmf.share.size, 1));
  source.read = [&](std::size_t first, std::size_t count, std::vector<float>& values) {
    const auto start = std::chrono::steady_clock::now();
    block.values.swap(values);  // resampled into the caller's buffer: one buffer of this size, not two
    resampler.resample(first, count, block);
    if (const std::size_t b = first / o.block_texels; !counted[b]) {
      counted[b] = 1;
      for (std::size_t i = 0; i < count; ++i)
        if (store.offsets[first + i + 1] > store.offsets[first + i])
          confidence_sum[b] += std::accumulate(&block.confidence[i * rows], &block.confidence[(i + 1) * rows], 0.0) / static_cast<double>(rows), ++confidence_texels[b];
    }
    if (filler) filler->fill(block);
    values.swap(block.values);
    result.resample_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress) progress(std::min(1.0, static_cast<double>(++reads) / total_reads));
  };
  result.compression = compress_dfmf(source, o.dfmf);
  if (o.dfmf.share.size > 1) {  // every rank's blocks (the others' are zero here)
    std::string mine;
    put_all(mine, confidence_sum), put_all(mine, confidence_texels);
    for (const std::string& theirs : o.dfmf.share.all_gather(mine)) {
      ByteReader in(theirs);
      const std::vector<double> sums = in.get_all<double>(blocks), counts = in.get_all<double>(blocks);
      for (std::size_t b = 0; b < blocks; ++b)
        if (!counted[b]) confidence_sum[b] += sums[b], confidence_texels[b] += counts[b];
    }
  }
  double sum = 0, seen = 0;
  for (std::size_t b = 0; b < blocks; ++b) sum += confidence_sum[b], seen += confidence_texels[b];
  result.mean_confidence = seen > 0 ? sum / seen : 0.0;
  return result;
}

Material btf_material(DfmfBtf btf, const HeightRaster& raster, const Eigen::MatrixXd& sensitivities, const WavelengthGrid& grid,
                      const std::vector<std::uint8_t>* seen) {
  if (btf.width != raster.width || btf.height != raster.height || static_cast<std::size_t>(sensitivities.rows()) != btf.channels.size())
    throw std::invalid_argument("btf_material: the BTF does not match the raster or the bands");
  if (seen) {  // unseen texels: the nearest seen texel's factors (an atlas's gutters read no black)
    const std::vector<std::int64_t> source = nearest_source(raster.width, raster.height, *seen);
    for (DfmfChannel& c : btf.channels)
      for (std::size_t t = 0; t < source.size(); ++t)
        if (!(*seen)[t] && source[t] >= 0) c.SxV.row(static_cast<Eigen::Index>(t)) = c.SxV.row(source[t]).eval();
  }
  const SpectralReconstruction reconstruction(grid, sensitivities);
  btf.ppmm = static_cast<float>(1 / raster.pitch_mm);
  Material m;
  m.heightfield = Heightfield(raster.width, raster.height, raster.pitch_mm, raster.height_mm);
  m.representations.push_back(std::make_shared<BtfDfmfRepresentation>(std::move(btf), grid, reconstruction.linear_operator().cast<float>()));
  return m;
}

SampleStore thin_samples(const SampleStore& store, double fraction, std::uint64_t seed) {
  SampleStore out;
  out.width = store.width, out.height = store.height, out.bands = store.bands;
  out.offsets.push_back(0);
  for (std::size_t t = 0; t < store.texels(); ++t) {
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + t);
    std::uniform_real_distribution<double> u;
    for (const Sample& s : store.of(t))
      if (u(rng) >= fraction) out.samples.push_back(s);
    out.offsets.push_back(out.samples.size());
  }
  return out;
}

}  // namespace spax
