// spax-bench btf: BTF resampling (Shepard onto Dome 1, with confidence), hole filling and DFMF
// compression throughput in texel · direction pairs per second per core, on a synthetic
// TAC7-like capture (fit/synthetic_btf_capture.hpp), against the Bonn pipeline's published
// figure (Schwartz et al. 2011: 25 h resampling + 8 h compression of 4.2 M texels × 22 801 pairs
// on 8 cores, about 1 × 10⁵ per core-second for the two together).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench.hpp"
#include "fit/btf_hole_fill.hpp"
#include "fit/btf_scan.hpp"
#include "fit/synthetic_btf_capture.hpp"
#include "render/heightfield.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int btf(int argc, char** argv) {
  std::size_t side = 32, bands = 10;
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

  ResampledBlock block;
  Stopwatch resample_clock;
  resampler.resample(0, texels, block);
  const double resample_s = resample_clock.seconds();

  Stopwatch fill_clock;
  ResampledBlock training = block;  // learn from every texel here
  const BtfHoleFiller filler(training, 0);
  filler.fill(block);
  const double fill_s = fill_clock.seconds();

  BtfSource source;
  source.width = source.height = side, source.block = 128, source.views = source.lights = dome;
  for (std::size_t b = 0; b <= bands; ++b) source.channel_names.push_back(std::to_string(b));
  source.colour_model = spectral_colour_model(bands + 1);
  source.read = [&](std::size_t first, std::size_t count, std::vector<float>& values) {
    const std::size_t n = pairs * (bands + 1);
    values.assign(block.values.begin() + static_cast<std::ptrdiff_t>(first * n), block.values.begin() + static_cast<std::ptrdiff_t>((first + count) * n));
  };
  DfmfOptions options;
  options.components = 16;
  Stopwatch compress_clock;
  const DfmfCompression dfmf = compress_dfmf(source, options);
  const double compress_s = compress_clock.seconds();

  const double bonn = 4.2e6 * 22801 / ((25.0 + 8.0) * 3600 * 8);
  auto rate = [&](double s) { return texel_pairs / s / cores; };
  const double total = rate(resample_s + fill_s + compress_s);
  std::printf("resampling     %8.2f s  %10.3g texel·pairs/s/core\n", resample_s, rate(resample_s));
  std::printf("hole filling   %8.2f s  %10.3g texel·pairs/s/core (basis from all %zu texels, then every texel projected)\n", fill_s, rate(fill_s), texels);
  std::printf("compression    %8.2f s  %10.3g texel·pairs/s/core (%zu channels × 16 components, %zu passes)\n", compress_s, rate(compress_s), bands + 1, dfmf.passes);
  std::printf("all three      %8.2f s  %10.3g texel·pairs/s/core; Bonn 2011: %.3g, so %.1f× (goal ≥ 20×)\n", resample_s + fill_s + compress_s, total, bonn, total / bonn);
  std::printf("{\"bench\":\"btf\",\"texels\":%zu,\"pairs\":%zu,\"bands\":%zu,\"cores\":%u,\"resample_per_core\":%.4g,\"fill_per_core\":%.4g,\"compress_per_core\":%.4g,"
              "\"total_per_core\":%.4g,\"bonn_per_core\":%.4g,\"ratio\":%.3g,\"luminance_error\":%.4g}\n",
              texels, pairs, bands + 1, cores, rate(resample_s), rate(fill_s), rate(compress_s), total, bonn, total / bonn, dfmf.channel_error[0]);
  return 0;
}

}  // namespace spax::bench
