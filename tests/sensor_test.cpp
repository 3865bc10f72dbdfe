#include <catch2/catch.hpp>

#include "spectral/error.hpp"
#include "spectral/camera/sensor.hpp"

using namespace spax;

TEST_CASE("sensor samples follow the noise model: mean and variance against signal") {
  const SensorModel s{0.8, 3.0, 5.0, 100, 20000, 12};
  std::mt19937_64 rng(42);
  // Photon transfer: at each signal level the sample mean and variance match the model.
  for (double electrons : {0.0, 50.0, 400.0, 3000.0}) {
    const int n = 40000;
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; ++k) {
      const double v = s.sample(electrons, 0.1, rng);
      sum += v, sum2 += v * v;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    INFO(electrons << " e-: mean " << mean << " (model " << s.mean_dn(electrons, 0.1) << "), variance " << var << " (model "
                   << s.variance_dn(electrons, 0.1) << ")");
    CHECK(mean == Approx(s.mean_dn(electrons, 0.1)).margin(4 * std::sqrt(s.variance_dn(electrons, 0.1) / n)));
    // The sample variance of n draws has a relative standard error of about sqrt(2/n).
    CHECK(var == Approx(s.variance_dn(electrons, 0.1)).epsilon(5 * std::sqrt(2.0 / n)));
  }
}

TEST_CASE("sensor saturation and ADC range, determinism, and bad parameters") {
  const SensorModel s{0.5, 2.0, 0.0, 64, 1000, 12};
  std::mt19937_64 rng(1);
  // Beyond full well every reading sits at black + full well / gain (± read noise).
  for (int k = 0; k < 100; ++k) CHECK(std::abs(s.sample(1e7, 0.01, rng) - (64 + 1000 / 0.5)) <= 6 * 2.0 / 0.5 + 1);
  const SensorModel tiny_well{0.1, 1.0, 0.0, 64, 1e6, 12};
  CHECK(tiny_well.sample(1e6, 0.01, rng) == 4095);  // clipped to the ADC range
  std::mt19937_64 a(7), b(7);
  for (int k = 0; k < 100; ++k) CHECK(s.sample(123.0, 0.02, a) == s.sample(123.0, 0.02, b));
  SensorModel bad = s;
  bad.gain = 0;
  CHECK_THROWS_WITH(bad.validate("camera cam0"), Catch::Matchers::Contains("camera cam0: gain"));
  bad = s;
  bad.black_level = 5000;
  CHECK_THROWS_AS(bad.validate("camera cam0"), InputError);
}
