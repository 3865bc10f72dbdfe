// HDR merge throughput at 4096² mono 16-bit, 3 exposures (or the given size and count), against
// the per-pixel double-precision reference in the same run, and against the memory-bandwidth
// limit measured here: the merge reads 2 bytes per pixel·exposure and writes 9 per pixel.
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "bench/bench.hpp"
#include "spectral/big_buffer.hpp"
#include "spectral/camera/hdr_merge.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {
namespace {

// Streams `bytes` in and `bytes_out` out per pass with the same threads as the merge: the
// bandwidth a kernel that touches each byte once could reach.
double stream_bandwidth(const std::vector<std::uint16_t>& in, std::vector<float>& out) {
  double best = 0;
  for (int repeat = 0; repeat < 3; ++repeat) {
    Stopwatch w;
    parallel_for(out.size(), [&](std::size_t b, std::size_t e) {
      for (std::size_t p = b; p < e; ++p) out[p] = static_cast<float>(in[2 * p] + in[2 * p + 1]);
    });
    const double s = w.seconds();
    best = std::max(best, static_cast<double>(in.size() * 2 + out.size() * 4) / s);
  }
  return best;
}

}  // namespace

int hdr(int argc, char** argv) {
  const std::size_t side = argc > 1 ? std::stoul(argv[1]) : 4096, count = argc > 2 ? std::stoul(argv[2]) : 3;
  const std::size_t pixels = side * side;
  const SensorModel sensor{2.5, 2.5, 1.0, 64, 10000, 12};
  // A scene spanning 5 decades of rate, so every code path (clipped, dark, censored) runs.
  std::vector<std::vector<std::uint16_t>> frames(count, std::vector<std::uint16_t>(pixels));
  std::vector<LinearBracket> brackets;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> log_rate(std::log(100.0), std::log(5e6)), unit(-0.5, 0.5);
  std::vector<double> rates(pixels);
  for (double& r : rates) r = std::exp(log_rate(rng));
  for (std::size_t i = 0; i < count; ++i) {
    const double t = 0.004 * std::pow(4.0, static_cast<double>(i));
    for (std::size_t p = 0; p < pixels; ++p) {
      const double e = std::min(rates[p] * t, sensor.full_well);
      // Gaussian-ish noise of the right size without the cost of a Poisson draw per pixel.
      const double dn = sensor.mean_dn(e, t) + std::sqrt(sensor.variance_dn(e, t)) * 3.4 * unit(rng);
      frames[i][p] = static_cast<std::uint16_t>(std::clamp(std::round(dn), 0.0, sensor.max_dn()));
    }
    brackets.push_back({frames[i], t});
  }
  BigBuffer<float> value(pixels), variance(pixels);
  BigBuffer<std::uint8_t> flags(pixels);
  merge_linear(brackets, sensor, value.data(), variance.data(), flags.data());  // warm-up, pages in
  double fast = 1e30;
  for (int repeat = 0; repeat < 3; ++repeat) {
    Stopwatch w;
    merge_linear(brackets, sensor, value.data(), variance.data(), flags.data());
    fast = std::min(fast, w.seconds());
  }
  Stopwatch r;
  merge_linear_reference(brackets, sensor, value.data(), variance.data(), flags.data());
  const double reference = r.seconds();

  std::vector<std::uint16_t> in(2 * pixels * count);
  std::vector<float> out(pixels * count);
  std::memset(in.data(), 1, in.size() * 2);
  std::memset(out.data(), 0, out.size() * 4);
  const double bandwidth = stream_bandwidth(in, out);
  const double bytes = static_cast<double>(pixels) * (2.0 * count + 9.0);
  const double limit = bandwidth / bytes * static_cast<double>(pixels * count) / 1e6;  // Mpixel·exposures/s
  const double work = static_cast<double>(pixels * count) / 1e6;
  std::printf("hdr: linear merge of %zu exposures at %zu² mono 16-bit, %u threads\n", count, side, default_thread_count());
  std::printf("  spax merge_linear    : %.3f s  %8.0f Mpixel·exposures/s\n", fast, work / fast);
  std::printf("  per-pixel reference  : %.3f s  %8.0f Mpixel·exposures/s (1 thread, doubles)  → %.1f×\n", reference, work / reference,
              reference / fast);
  std::printf("  memory bandwidth     : %.1f GB/s streamed → limit %.0f Mpixel·exposures/s; merge at %.2f of it\n", bandwidth / 1e9,
              limit, work / fast / limit);
  std::printf("{\"bench\":\"hdr\",\"side\":%zu,\"exposures\":%zu,\"threads\":%u,\"mpixel_exposures_per_s\":%.1f,"
              "\"baseline_mpixel_exposures_per_s\":%.1f,\"bandwidth_limit_mpixel_exposures_per_s\":%.1f,\"fraction_of_limit\":%.3f}\n",
              side, count, default_thread_count(), work / fast, work / reference, limit, work / fast / limit);
  return 0;
}

}  // namespace spax::bench
