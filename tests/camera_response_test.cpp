#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "spectral/camera/camera_response.hpp"
#include "spectral/error.hpp"

using namespace spax;

namespace {

// A simulated non-linear 8-bit camera: z = 255 · f(E t) + noise, with a known response f.
struct Camera {
  double (*f)(double);
  double (*f_inverse)(double);
};
double gamma_f(double x) { return std::pow(std::clamp(x, 0.0, 1.0), 1 / 2.2); }
double gamma_inv(double y) { return std::pow(y, 2.2); }
// An S-shaped film-like curve: a log-logistic toe and shoulder.
double s_curve_f(double x) { return x <= 0 ? 0.0 : std::pow(x, 0.8) / (std::pow(x, 0.8) + 0.25); }
double s_curve_inv(double y) { return std::pow(0.25 * y / (1 - y), 1 / 0.8); }

struct Shot {
  std::vector<std::vector<std::uint16_t>> frames;
  std::vector<ResponseBracket> brackets;
  std::vector<double> irradiance;
};

Shot shoot(const Camera& camera, const std::vector<double>& times, std::uint64_t seed, double noise = 0.5) {
  Shot s;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> log_e(-5, 2.5);
  std::normal_distribution<double> n(0, noise);
  for (int p = 0; p < 96 * 64; ++p) s.irradiance.push_back(std::exp(log_e(rng)));
  for (double t : times) {
    std::vector<std::uint16_t> f;
    for (double e : s.irradiance) f.push_back(static_cast<std::uint16_t>(std::clamp(std::round(255 * camera.f(e * t) + n(rng)), 0.0, 255.0)));
    s.frames.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < times.size(); ++i) s.brackets.push_back({s.frames[i], times[i]});
  return s;
}

// Largest relative error of exp(g) against the true inverse response over levels lo..hi, after
// removing the unknown scale (g is fixed only up to a constant) by the median log ratio.
double worst_relative_error(const CameraResponse& r, const Camera& camera, int lo, int hi) {
  std::vector<double> d;
  for (int z = lo; z <= hi; ++z) d.push_back(r.g[z] - std::log(camera.f_inverse(z / 255.0)));
  std::vector<double> sorted = d;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double offset = sorted[sorted.size() / 2];
  double worst = 0;
  for (double v : d) worst = std::max(worst, std::abs(std::exp(v - offset) - 1));
  return worst;
}

const std::vector<double> kTimes{1 / 64.0, 1 / 16.0, 0.25, 1.0, 4.0};

}  // namespace

TEST_CASE("response recovery: Debevec recovers known curves within 2 % over the used range, strictly increasing, in any order") {
  for (const Camera& camera : {Camera{gamma_f, gamma_inv}, Camera{s_curve_f, s_curve_inv}}) {
    const Shot s = shoot(camera, kTimes, 4);
    const CameraResponse debevec = recover_response_debevec(s.brackets, 256);
    REQUIRE(debevec.levels() == 256);
    // The used range: levels where a quantisation step is < 2 % of the exposure (z ≥ 16 for the
    // gamma curve), up to 10 levels below clipping (above, readings are clipped noise).
    const double d = worst_relative_error(debevec, camera, 16, 245);
    INFO("worst relative error over 16..245: Debevec " << d);
    CHECK(d < 0.02);
    // Strictly increasing everywhere by constraint (the increments are ≥ 1e-4).
    for (std::size_t z = 1; z < 256; ++z) CHECK(debevec.g[z] - debevec.g[z - 1] >= 1e-4 * 0.999);
    // The brackets longest first: the same curve (to the sums' rounding).
    const std::vector<ResponseBracket> reversed(s.brackets.rbegin(), s.brackets.rend());
    const CameraResponse back = recover_response_debevec(reversed, 256);
    for (std::size_t z = 0; z < 256; ++z) CHECK(back.g[z] == Approx(debevec.g[z]).margin(1e-9));
  }
}

TEST_CASE("response recovery: noisy, mostly bright brackets with few dark pixels still give an increasing curve") {
  // Noise of 3 levels and two exposures only: the dark end is seen by few, noisy values, where an
  // unconstrained solve bends back (g(0) above g(3) was seen on a real bracket).
  const Camera camera{gamma_f, gamma_inv};
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0, 3.0);
  std::uniform_real_distribution<double> log_e(-1.5, 0.5);
  std::vector<double> e(6000);
  for (double& v : e) v = std::exp(log_e(rng));
  std::vector<std::vector<std::uint16_t>> frames;
  std::vector<ResponseBracket> brackets;
  for (double t : {0.01, 0.5}) {
    std::vector<std::uint16_t> f;
    for (double v : e) f.push_back(static_cast<std::uint16_t>(std::clamp(std::round(255 * camera.f(v * t) + n(rng)), 0.0, 255.0)));
    frames.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < frames.size(); ++i) brackets.push_back({frames[i], i == 0 ? 0.01 : 0.5});
  const CameraResponse r = recover_response_debevec(brackets, 256);
  for (std::size_t z = 1; z < 256; ++z) CHECK(r.g[z] > r.g[z - 1]);
}

TEST_CASE("response merge: irradiance from the recovered curve, clipped values never counted") {
  const Camera camera{gamma_f, gamma_inv};
  const Shot s = shoot(camera, kTimes, 8);
  const CameraResponse r = recover_response_debevec(s.brackets, 256);
  const ResponseMerge m = merge_with_response(s.brackets, r);
  // Scale: g(128)=0 ↔ exposure gamma_inv(128/255).
  const double scale = gamma_inv(128 / 255.0) / std::exp(r.g[128]);
  double rel2 = 0;
  for (std::size_t p = 0; p < s.irradiance.size(); ++p) rel2 += std::pow(m.irradiance[p] * scale / s.irradiance[p] - 1, 2);
  INFO("relative rms " << std::sqrt(rel2 / s.irradiance.size()));
  CHECK(std::sqrt(rel2 / s.irradiance.size()) < 0.02);
  CHECK(m.unusable == 0);
  // Each usable value re-predicted from the merge through the curve: the grey-level noise (0.5)
  // and the quantisation (1/√12) set the floor, sqrt(0.25 + 0.083) = 0.58, less what the fit absorbs.
  double sq = 0;
  std::size_t count = 0;
  for (const ResponseBracket& b : s.brackets)
    for (std::size_t p = 0; p < s.irradiance.size(); ++p) {
      if (b.values[p] < 5 || b.values[p] > 250) continue;
      const double y = std::log(m.irradiance[p] * b.exposure_s);
      const std::size_t z = static_cast<std::size_t>(std::lower_bound(r.g.begin(), r.g.end(), y) - r.g.begin());
      const double predicted = z == 0 ? 0.0 : z >= 256 ? 255.0 : static_cast<double>(z - 1) + (y - r.g[z - 1]) / (r.g[z] - r.g[z - 1]);
      sq += std::pow(b.values[p] - predicted, 2), ++count;
    }
  INFO("re-prediction RMS " << std::sqrt(sq / static_cast<double>(count)) << " grey levels over " << count << " values");
  CHECK(std::sqrt(sq / static_cast<double>(count)) < 0.62);

  // A pixel clipped in every exposure: a lower bound from the shortest exposure.
  std::vector<std::uint16_t> white(4, 255), black(4, 0);
  const std::vector<ResponseBracket> clipped{{white, 0.5}, {white, 1.0}};
  const ResponseMerge c = merge_with_response(clipped, linear_response(256));
  CHECK(c.unusable == 4);
  CHECK(c.irradiance[0] == Approx(2.0));
  const std::vector<ResponseBracket> dark{{black, 0.5}, {black, 1.0}};
  CHECK(merge_with_response(dark, linear_response(256)).irradiance[0] == Approx(0.5 / 255.0));
}

TEST_CASE("response recovery: 16-bit data, and refused input") {
  // A 16-bit gamma camera: solved on 256 bins, g interpolated to every level.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> log_e(-5, 2.5);
  std::vector<double> e(8000);
  for (double& v : e) v = std::exp(log_e(rng));
  std::vector<std::vector<std::uint16_t>> frames;
  std::vector<ResponseBracket> brackets;
  for (double t : kTimes) {
    std::vector<std::uint16_t> f;
    for (double v : e) f.push_back(static_cast<std::uint16_t>(std::round(65535 * gamma_f(v * t))));
    frames.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < kTimes.size(); ++i) brackets.push_back({frames[i], kTimes[i]});
  const CameraResponse r = recover_response_debevec(brackets, 65536);
  REQUIRE(r.levels() == 65536);
  const double offset = r.g[32768] - std::log(gamma_inv(32768 / 65535.0));
  for (int z = 4096; z < 65000; z += 997) CHECK(std::exp(r.g[z] - offset) / gamma_inv(z / 65535.0) == Approx(1).epsilon(0.02));

  std::vector<std::uint16_t> a(10, 3), b(11, 3);
  CHECK_THROWS_AS(recover_response_debevec(std::vector<ResponseBracket>{{a, 1}}, 256), InputError);
  CHECK_THROWS_WITH(recover_response_debevec(std::vector<ResponseBracket>{{a, 1}, {b, 2}}, 256), Catch::Matchers::Contains("different size"));
  std::vector<std::uint16_t> flat(10, 255);
  CHECK_THROWS_WITH(recover_response_debevec(std::vector<ResponseBracket>{{flat, 1}, {flat, 2}}, 256), Catch::Matchers::Contains("no pixel has two usable"));
}
