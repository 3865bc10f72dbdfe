#include <catch2/catch.hpp>

#include <random>

#include "spectral/error.hpp"
#include "spectral/camera/hdr_merge.hpp"
#include "spectral/camera/photon_transfer.hpp"

using namespace spax;

TEST_CASE("photon transfer: gain and read noise from dark frames and brackets of a textured scene") {
  for (const SensorModel truth : {SensorModel{2.5, 2.5, 1.0, 64, 10000, 12}, SensorModel{0.6, 6.0, 5.0, 200, 20000, 16}}) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> log_rate(std::log(1e3), std::log(2e5));
    const double times[2] = {0.01, 0.04};
    std::vector<double> rate(60000);
    for (double& r : rate) r = std::exp(log_rate(rng)) * truth.full_well / 10000;  // a scene, not a flat target
    std::vector<std::uint16_t> dark(20000), s(rate.size()), l(rate.size());
    for (auto& v : dark) v = truth.sample(0, 0.04, rng);
    for (std::size_t i = 0; i < rate.size(); ++i) s[i] = truth.sample(rate[i] * times[0], times[0], rng), l[i] = truth.sample(rate[i] * times[1], times[1], rng);
    const std::vector<DarkSample> darks{{dark}};
    const std::vector<BracketPair> pairs{{s, l, 4.0, truth.mean_dn(0, times[0]), truth.mean_dn(0, times[1]), saturation_dn(truth)}};
    const NoiseEstimate e = estimate_sensor_noise(darks, pairs);
    INFO("gain " << e.gain << " (truth " << truth.gain << "), read noise " << e.read_noise << " (truth " << truth.read_noise << ")");
    CHECK(e.gain == Approx(truth.gain).epsilon(0.02));  // 0.5 % measured
    CHECK(e.read_noise == Approx(truth.read_noise).epsilon(0.03));  // 0.8 % measured
  }
}

TEST_CASE("photon transfer: too little data is refused") {
  std::vector<std::uint16_t> a(10, 64);
  CHECK_THROWS_WITH(estimate_sensor_noise({}, {}), Catch::Matchers::Contains("no dark frames"));
  std::vector<std::uint16_t> dark(1000, 64);
  const std::vector<DarkSample> darks{{dark}};
  const std::vector<BracketPair> pairs{{a, a, 4, 64, 64, 4000}};
  CHECK_THROWS_WITH(estimate_sensor_noise(darks, pairs), Catch::Matchers::Contains("fewer than 1000 pixels"));
}
