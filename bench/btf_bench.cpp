// spax-bench btf: BTF resampling (Shepard onto Dome 1, with confidence), hole filling and DFMF
// compression throughput in texel · direction pairs per second per core, on a synthetic
// TAC7-like capture (fit/btf/synthetic_btf_capture.hpp), against the Bonn pipeline's published
// figure (Schwartz et al. 2011: 25 h resampling + 8 h compression of 4.2 M texels × 22 801 pairs
// on 8 cores, about 1 × 10⁵ per core-second for the two together).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench.hpp"
#include "fit/btf/btf_hole_fill.hpp"
#include "fit/btf/btf_scan.hpp"
#include "fit/btf/synthetic_btf_capture.hpp"
#include "render/surface/heightfield.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int btf(int argc, char** argv) {
  std::size_t side = 64, bands = 10;  // 64²: the fixed costs (the basis, first touch of the buffers, small factorisations) weigh less, as in a real raster
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--side") side = std::strtoul(argv[i + 1], nullptr, 10);
    else if (a == "--bands") bands = std::strtoul(argv[i + 1], nullptr, 10);
  }
  const unsigned cores = default_thread_count();
  const SyntheticBtfCapture capture = synthetic_btf_capture(side, side, bands);
  const Heightfield flat(side, side, 1.0, std::vector<float>(side * side, 0.0f));
  const std::vector<BtfDirection> dome = dome1_directions();
  const BtfResampler resampler(capture.store, flat, 0, dome, dome);
  const std::size_t texels = side * side, pairs = resampler.rows();
  const double texel_pairs = static_cast<double>(texels) * static_cast<double>(pairs);
  std::printf("synthetic capture: %zu × %zu texels, %zu bands, %zu samples per texel; Dome 1: %zu direction pairs; %u cores\n", side, side, bands + 1,
              capture.store.samples.size() / texels, pairs, cores);

  // One pass in blocks of 128 texels, as the scan reads them (one buffer, reused: warmed first,
  // as the scan's is after its first block).
  const std::size_t block_texels = 128;
  ResampledBlock block, training;
  resampler.resample(0, std::min(texels, 2 * block_texels), training);
  resampler.resample(0, std::min(texels, block_texels), block);
  Stopwatch learn_clock;
  const BtfHoleFiller filler(training, 0);
  const double learn_s = learn_clock.seconds();
  double resample_s = 0, project_s = 0;
  for (std::size_t first = 0; first < texels; first += block_texels) {
    Stopwatch resample_clock;
    resampler.resample(first, std::min(block_texels, texels - first), block);
    resample_s += resample_clock.seconds();
    Stopwatch project_clock;
    filler.fill(block);
    project_s += project_clock.seconds();
  }
  block = {}, training = {};

  // The whole backend as spax scan runs it: the basis from the best-covered 128 of 256 texels,
  // then every pass of the lockstep DFMF (16 components, 1 power iteration) resampling and
  // filling its blocks again. Three runs (this machine's timings vary by ±10 %); the median.
  BtfScanOptions options;
  std::vector<double> runs, without_basis;
  BtfScanResult scan;
  double scan_fastest = 0;
  for (int run = 0; run < 3; ++run) {
    Stopwatch scan_clock;
    BtfScanResult r = scan_btf(capture.store, flat, options);
    runs.push_back(scan_clock.seconds()), without_basis.push_back(runs.back() - r.training_seconds);
    if (runs.back() <= *std::min_element(runs.begin(), runs.end())) scan = std::move(r), scan_fastest = runs.back();
  }
  auto median3 = [](std::vector<double> v) { return std::sort(v.begin(), v.end()), v[1]; };
  const double scan_s = median3(runs), at_scale_s = median3(without_basis);
  const double compress_s = scan_fastest - scan.training_seconds - scan.resample_seconds;
  const double bonn = 4.2e6 * 22801 / ((25.0 + 8.0) * 3600 * 8);
  auto rate = [&](double s) { return texel_pairs / s / cores; };
  std::printf("one resampling pass      %8.2f s  %10.3g texel·pairs/s/core\n", resample_s, rate(resample_s));
  std::printf("hole-filling basis       %8.2f s  (NMF of %zu texels)\n", learn_s, std::min(texels, 2 * block_texels));
  std::printf("one hole-filling pass    %8.2f s  %10.3g texel·pairs/s/core\n", project_s, rate(project_s));
  std::printf("the backend end to end   %8.2f s  %10.3g texel·pairs/s/core (median of %.2f, %.2f, %.2f s)\n", scan_s, rate(scan_s), runs[0], runs[1], runs[2]);
  std::printf("  fastest run: basis %.2f s (resampling 256 texels, NMF of the best 128), %zu passes of resampling + filling %.2f s, decorrelation + SVD %.2f s\n",
              scan.training_seconds, scan.compression.passes, scan.resample_seconds, compress_s);
  // The basis is a fixed cost (128 texels, whatever the raster); Bonn's figure is for 4.2 M texels.
  std::printf("  without the basis' fixed cost (a large raster): %.3g texel·pairs/s/core\n", rate(at_scale_s));
  std::printf("Bonn 2011 (resampling + compression): %.3g texel·pairs/s/core; spax end to end: %.1f× (%.1f× without the fixed cost; goal ≥ 20×)\n", bonn,
              rate(scan_s) / bonn, rate(at_scale_s) / bonn);
  std::printf("{\"bench\":\"btf\",\"texels\":%zu,\"pairs\":%zu,\"bands\":%zu,\"cores\":%u,\"resample_per_core\":%.4g,\"fill_per_core\":%.4g,\"end_to_end_per_core\":%.4g,"
              "\"at_scale_per_core\":%.4g,\"passes\":%zu,\"bonn_per_core\":%.4g,\"ratio\":%.3g,\"ratio_at_scale\":%.3g,\"luminance_error\":%.4g}\n",
              texels, pairs, bands + 1, cores, rate(resample_s), rate(project_s), rate(scan_s), rate(at_scale_s), scan.compression.passes, bonn,
              rate(scan_s) / bonn, rate(at_scale_s) / bonn, scan.compression.channel_error[0]);
  return 0;
}

}  // namespace spax::bench
