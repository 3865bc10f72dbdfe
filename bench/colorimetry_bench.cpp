// Reflectance → L*a*b* throughput: the batched path (precomputed weights, float, threads)
// against a naive loop that interpolates illuminant and CMFs per spectrum and band.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int colorimetry(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::stoul(argv[1]) : 1000000;
  const WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  const std::size_t bands = grid.count;
  const Observer& observer = Observer::cie1931();
  const SampledSpectrum d65 = illuminant_by_name("D65");

  // Smooth random reflectances (a few Gaussian bumps), as pigments are.
  std::vector<float> spectra(count * bands);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (std::size_t i = 0; i < count; ++i) {
    const float centre = 400.f + 350.f * u(rng), width = 30.f + 100.f * u(rng), base = 0.05f + 0.3f * u(rng);
    for (std::size_t k = 0; k < bands; ++k) {
      const float d = (static_cast<float>(grid[k]) - centre) / width;
      spectra[i * bands + k] = std::min(1.f, base + 0.6f * std::exp(-d * d));
    }
  }
  std::vector<float> lab(3 * count);

  // Batched path, one thread and all threads.
  const TristimulusWeights weights = TristimulusWeights::for_reflectance(observer, d65, grid);
  auto run_batched = [&](unsigned threads) {
    Stopwatch watch;
    parallel_for(
        count,
        [&](std::size_t begin, std::size_t end) {
          reflectances_to_lab(weights, std::span<const float>(spectra).subspan(begin * bands, (end - begin) * bands),
                              std::span<float>(lab).subspan(3 * begin, 3 * (end - begin)));
        },
        threads);
    return watch.seconds();
  };
  run_batched(1);  // warm-up: page in the buffers
  const double t1 = run_batched(1);
  const unsigned threads = default_thread_count();
  const double tn = run_batched(threads);

  // Naive baseline on a subset: per spectrum and band, interpolate S and the CMFs, sum in double.
  const std::size_t naive_count = std::min<std::size_t>(count, 100000);
  double checksum_error = 0;
  Stopwatch watch;
  for (std::size_t i = 0; i < naive_count; ++i) {
    double X = 0, Y = 0, Z = 0, Yn = 0, Xn = 0, Zn = 0;
    for (std::size_t k = 0; k < bands; ++k) {
      const double lambda = grid[k], s = d65.at(lambda, Extrapolation::Zero), r = spectra[i * bands + k];
      const double xb = observer.xbar.at(lambda, Extrapolation::Zero), yb = observer.ybar.at(lambda, Extrapolation::Zero),
                   zb = observer.zbar.at(lambda, Extrapolation::Zero);
      X += s * r * xb, Y += s * r * yb, Z += s * r * zb;
      Xn += s * xb, Yn += s * yb, Zn += s * zb;
    }
    const Eigen::Vector3d l = xyz_to_lab({X, Y, Z}, {Xn, Yn, Zn});
    checksum_error = std::max(checksum_error, (l - Eigen::Vector3d(lab[3 * i], lab[3 * i + 1], lab[3 * i + 2])).cwiseAbs().maxCoeff());
  }
  const double naive_rate = naive_count / watch.seconds();

  const double rate1 = count / t1, raten = count / tn;
  std::printf("colorimetry: %zu spectra × %zu bands (380–780 nm at 10 nm), D65, CIE 1931\n", count, bands);
  std::printf("  batched, 1 thread : %8.3f s  %10.0f spectra/s  %7.1f M spectrum·bands/s\n", t1, rate1, rate1 * bands / 1e6);
  std::printf("  batched, %u threads: %8.3f s  %10.0f spectra/s  %7.1f M spectrum·bands/s\n", threads, tn, raten, raten * bands / 1e6);
  std::printf("  naive loop        : %10.0f spectra/s (on %zu spectra)  → batched is %.1f× (1 thread)\n", naive_rate,
              naive_count, rate1 / naive_rate);
  std::printf("  max |ΔLab| batched (float) vs naive (double): %.2e\n", checksum_error);
  std::printf("{\"bench\":\"colorimetry\",\"spectra\":%zu,\"bands\":%zu,\"threads\":%u,\"spectra_per_s\":%.0f,"
              "\"spectra_per_s_1thread\":%.0f,\"spectrum_bands_per_s_per_core\":%.0f,\"baseline_spectra_per_s\":%.0f,"
              "\"ratio_vs_baseline_1thread\":%.2f,\"max_lab_difference\":%.3g}\n",
              count, bands, threads, raten, rate1, rate1 * bands, naive_rate, rate1 / naive_rate, checksum_error);
  return 0;
}

}  // namespace spax::bench
