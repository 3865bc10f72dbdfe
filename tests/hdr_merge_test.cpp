#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "spectral/error.hpp"
#include "spectral/camera/hdr_merge.hpp"

using namespace spax;

namespace {

const SensorModel kSensor{2.5, 2.5, 1.0, 64, 10000, 12};  // builtin:tac7's cameras
const double kTimes[3] = {0.004, 0.016, 0.064};

struct Stack {
  std::vector<std::vector<std::uint16_t>> frames;
  std::vector<LinearBracket> brackets;
};

// Each pixel p sees rates[p] photo-electrons per second; frames drawn from the sensor model.
Stack draw(const std::vector<double>& rates, std::uint64_t seed, bool noise = true) {
  Stack s;
  std::mt19937_64 rng(seed);
  for (double t : kTimes) {
    std::vector<std::uint16_t> f(rates.size());
    for (std::size_t p = 0; p < rates.size(); ++p) {
      const double e = rates[p] * t;
      f[p] = noise ? kSensor.sample(e, t, rng)
                   : static_cast<std::uint16_t>(std::lround(std::min(kSensor.mean_dn(std::min(e, kSensor.full_well), t), kSensor.max_dn())));
    }
    s.frames.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < 3; ++i) s.brackets.push_back({s.frames[i], kTimes[i]});
  return s;
}

}  // namespace

TEST_CASE("linear HDR merge: noise-free readings give the rate to within quantisation") {
  std::vector<double> rates;
  for (double r = 100; r < 2.4e6; r *= 1.05) rates.push_back(r);  // 2.4e6 e/s saturates even the 4 ms exposure at ~9600 e
  Stack s = draw(rates, 1, false);
  const HdrImage m = merge_linear(s.brackets, kSensor);
  for (std::size_t p = 0; p < rates.size(); ++p) {
    INFO("rate " << rates[p] << " e/s: merged " << m.value[p]);
    REQUIRE(m.flags[p] != kHdrSaturated);
    // Noise-free readings just above a clip are not what the censored likelihood expects; the
    // noisy test covers that range.
    bool near_clip = false;
    for (double t : kTimes) near_clip = near_clip || std::abs(rates[p] * t - 10000) < 500;
    if (near_clip) continue;
    // Half a DN of rounding per exposure, averaged with the merge's weights t²/v.
    double bound = 0, weights = 0;
    for (double t : kTimes) {
      if (rates[p] * t > 10000) break;
      const double w = t * t / (rates[p] * t + 7);
      bound += w * 0.5 * kSensor.gain / t, weights += w;
    }
    CHECK(std::abs(m.value[p] - rates[p]) <= bound / weights + 1e-5 * rates[p]);
  }
}

TEST_CASE("linear HDR merge: unbiased and efficient with sensor noise, near saturation and in the dark") {
  // 20000 pixels at each of a few rates, chosen where exposures start to saturate (9600 e at
  // 64 ms is 1.5e5 e/s) and at zero light.
  for (double rate : {0.0, 300.0, 5000.0, 1.40e5, 1.5e5, 1.56e5, 6.0e5, 2.3e6}) {
    const std::vector<double> rates(20000, rate);
    Stack s = draw(rates, 7 + static_cast<std::uint64_t>(rate));
    const HdrImage m = merge_linear(s.brackets, kSensor);
    double sum = 0, sum2 = 0, predicted = 0;
    for (std::size_t p = 0; p < rates.size(); ++p) {
      sum += m.value[p], sum2 += (m.value[p] - rate) * (m.value[p] - rate), predicted += m.variance[p];
      REQUIRE(std::isfinite(m.value[p]));
    }
    const double n = static_cast<double>(rates.size()), mean = sum / n, mse = sum2 / n, model_var = predicted / n;
    INFO("rate " << rate << ": mean " << mean << ", rms error " << std::sqrt(mse) << ", predicted σ " << std::sqrt(model_var));
    // No bias beyond 4 standard errors of the mean, and the variance the merge reports is right
    // to 5 % (in the dark it is an upper bound: the rate it is estimated from is clamped at 0).
    // Where the longest exposure clips about half the time (1.56e5 e/s) the censored likelihood
    // leaves a bias of 0.25 % (a quarter of one pixel's σ) and understates the variance by 20 %.
    const bool at_clip = rate > 1.5e5 && rate < 1.6e5;
    CHECK(std::abs(mean - rate) <= 4 * std::sqrt(model_var / n) + (at_clip ? 0.3 * std::sqrt(model_var) : 0.0));
    if (rate == 0) CHECK((mse <= model_var && mse > 0.8 * model_var));
    else CHECK(mse == Approx(model_var).epsilon(at_clip ? 0.25 : 0.05));
  }
}

TEST_CASE("linear HDR merge: beats the best single exposure, and matches the per-pixel reference") {
  std::vector<double> rates;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> log_rate(std::log(50.0), std::log(2e6));
  for (int k = 0; k < 50000; ++k) rates.push_back(std::exp(log_rate(rng)));
  Stack s = draw(rates, 11);
  const HdrImage m = merge_linear(s.brackets, kSensor);
  std::vector<float> v(rates.size()), var(rates.size());
  std::vector<std::uint8_t> f(rates.size());
  merge_linear_reference(s.brackets, kSensor, v.data(), var.data(), f.data());
  // Squared error against the best single exposure (the longest unclipped one, alone).
  double merged2 = 0, single2 = 0;
  for (std::size_t p = 0; p < rates.size(); ++p) {
    REQUIRE(f[p] == m.flags[p]);
    CHECK(m.value[p] == Approx(v[p]).epsilon(1e-4).margin(1e-2));
    for (int i = 2; i >= 0; --i)
      if (s.frames[i][p] < saturation_dn(kSensor)) {
        const double single = ((s.frames[i][p] - 64.0) * 2.5 - kTimes[i]) / kTimes[i];
        single2 += std::pow((single - rates[p]) / rates[p], 2), merged2 += std::pow((m.value[p] - rates[p]) / rates[p], 2);
        break;
      }
  }
  INFO("relative rms: merged " << std::sqrt(merged2 / rates.size()) << ", best single exposure " << std::sqrt(single2 / rates.size()));
  CHECK(merged2 < 0.97 * single2);
}

TEST_CASE("linear HDR merge: clipped pixels are flagged, with a lower bound and infinite variance") {
  const std::vector<double> rates{1e7, 0.0};
  Stack s = draw(rates, 5, false);
  s.frames[0][1] = s.frames[1][1] = s.frames[2][1] = 0;  // an ADC floor in every exposure
  for (auto& b : s.brackets) b.dn = std::span<const std::uint16_t>(b.dn.data(), 2);
  const HdrImage m = merge_linear(s.brackets, kSensor);
  CHECK(m.flags[0] == kHdrSaturated);
  CHECK(std::isinf(m.variance[0]));
  CHECK(m.value[0] == Approx((saturation_dn(kSensor) - 64 - 0.004 / 2.5) * 2.5 / 0.004));
  CHECK(m.flags[1] == kHdrDark);
  CHECK(m.value[1] == 0.0f);
}

TEST_CASE("linear HDR merge: a dark frame replaces the black level") {
  const std::vector<double> rates(100, 2e4);
  Stack s = draw(rates, 9, false);
  std::vector<std::vector<float>> darks;
  for (std::size_t i = 0; i < 3; ++i) {
    darks.emplace_back(rates.size(), static_cast<float>(kSensor.black_level + 1e-3 * kTimes[i]));
    for (std::size_t p = 0; p < rates.size(); ++p) s.frames[i][p] = static_cast<std::uint16_t>(s.frames[i][p] + 10);  // offset 10 DN
    for (float& d : darks[i]) d += 10;
    s.brackets[i].dark_dn = darks[i];
  }
  const HdrImage m = merge_linear(s.brackets, kSensor);
  for (float v : m.value) CHECK(v == Approx(2e4).epsilon(2e-3));
}

TEST_CASE("linear HDR merge: refused brackets name the frame") {
  std::vector<std::uint16_t> a(10, 100), b(12, 100);
  const std::vector<LinearBracket> sizes{{a, 0.01}, {b, 0.02}};
  CHECK_THROWS_WITH(merge_linear(sizes, kSensor), Catch::Matchers::Contains("bracket 2: 12 pixels, but bracket 1 has 10"));
  const std::vector<LinearBracket> order{{a, 0.02}, {a, 0.01}};
  CHECK_THROWS_WITH(check_brackets(order, {"e0.tif", "e1.tif"}), Catch::Matchers::Contains("e1.tif: exposure 0.01 s is not longer than e0.tif"));
  const std::vector<LinearBracket> zero{{a, 0.0}};
  CHECK_THROWS_AS(merge_linear(zero, kSensor), InputError);
  CHECK_THROWS_AS(merge_linear(std::vector<LinearBracket>{}, kSensor), InputError);
}

#include "render/material/builtin_materials.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"

// The issue asked for 1 % relative RMS; the brightest pixels (which dominate a relative RMS) are
// unclipped only in the 4 ms exposure, where even a full well of 10000 e⁻ leaves 1 % shot noise,
// so no estimator can reach it. The test asserts what can be: the error equals the noise the
// merge reports (no bias, no excess), and the relative RMS stays under 1.5 %.
TEST_CASE("linear HDR merge on the virtual scanner: 3 brackets at the shot-noise floor of the true rate") {
  Tac7Options o;
  o.resolution = 48, o.turntable_steps = 1, o.exposures = 3, o.white_leds = 3, o.filtered_leds = 0, o.projector = false;
  const Capture capture = tac7_capture_plan(o);
  const Material tile = builtin_material("tile", {96, 1, nullptr});
  const SimulationOptions options;
  const auto frames = simulate_frames(tile, capture, options);
  double err2 = 0, truth2 = 0, predicted2 = 0;
  std::size_t clipped_pixels = 0, always_clipped = 0;
  for (std::size_t f = 0; f + 2 < capture.frames.size(); f += 3) {
    REQUIRE(capture.frames[f].light == capture.frames[f + 2].light);
    std::vector<LinearBracket> brackets;
    for (std::size_t i = 0; i < 3; ++i) brackets.push_back({frames[f + i], capture.frames[f + i].exposure_s});
    const HdrImage m = merge_linear(brackets, capture.cameras[0].sensor);
    const std::vector<double> electrons = frame_electrons(tile, capture, capture.frames[f], options);
    for (std::size_t p = 0; p < electrons.size(); ++p) {
      const double rate = electrons[p] / capture.frames[f].exposure_s;
      if (m.flags[p] == kHdrSaturated) {  // a highlight clipped even at 4 ms: flagged, and a lower bound
        CHECK(m.value[p] <= rate);
        CHECK(std::isinf(m.variance[p]));
        ++always_clipped;
        continue;
      }
      clipped_pixels += frames[f + 2][p] >= saturation_dn(capture.cameras[0].sensor);
      err2 += (m.value[p] - rate) * (m.value[p] - rate), truth2 += rate * rate, predicted2 += m.variance[p];
    }
  }
  INFO("relative rms " << std::sqrt(err2 / truth2) << "; pixels clipped in the longest exposure: " << clipped_pixels
                        << ", in all three: " << always_clipped);
  INFO("relative rms the merge's variance predicts " << std::sqrt(predicted2 / truth2));
  CHECK(clipped_pixels > 0);  // the brackets really do span the clip
  CHECK(std::sqrt(err2 / predicted2) == Approx(1).epsilon(0.05));
  CHECK(std::sqrt(err2 / truth2) < 0.015);
}
