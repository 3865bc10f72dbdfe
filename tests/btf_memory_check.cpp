// The BTF backend compresses a BTF twice the size of a memory limit while its peak resident
// memory stays under the limit: a synthetic capture of 46 × 46 texels, 4 bands, resampled onto
// Dome 1 (151 × 151 pairs) is 2116 × 22801 × 4 floats = 772 MB; the limit is 380 MB. The BTF is
// never held: each pass of the streamed SVD resamples its block again. A process of its own, so
// the peak is this job's alone. Exit 0 when under the limit.
#include <sys/resource.h>

#include <cstdio>

#include "fit/btf/btf_scan.hpp"
#include "fit/btf/synthetic_btf_capture.hpp"
#include "under_asan.hpp"

int main() {
  SPAX_SKIP_MEMORY_CHECK_UNDER_ASAN();
  using namespace spax;
  const std::size_t side = 46, bands = 3;
  const double limit_mb = 380;
  const SyntheticBtfCapture capture = synthetic_btf_capture(side, side, bands);
  const Heightfield surface(side, side, 1.0, std::vector<float>(side * side, 0.0f));
  BtfScanOptions options;  // Dome 1, hole filling, 16 components
  options.block_texels = 32;
  const double btf_mb = static_cast<double>(side * side) * 151 * 151 * (bands + 1) * 4 / 1e6;
  const BtfScanResult r = scan_btf(capture.store, surface, options);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double peak_mb = static_cast<double>(usage.ru_maxrss) * 1024 / 1e6;
  std::printf("BTF of %.0f MB (%zu texels × 22801 pairs × %zu bands, f32) compressed in %zu passes; peak resident memory %.0f MB, limit %.0f MB; "
              "luminance channel error %.4f\n",
              btf_mb, side * side, bands + 1, r.compression.passes, peak_mb, limit_mb, r.compression.channel_error[0]);
  if (btf_mb < 2 * limit_mb) return std::printf("FAIL: the BTF is not twice the limit\n"), 1;
  if (peak_mb >= limit_mb) return std::printf("FAIL: over the limit\n"), 1;
  return 0;
}
