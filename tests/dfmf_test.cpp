#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/QR>

#include "fit/btf/dfmf_compress.hpp"
#include "render/brdf/local_frame.hpp"
#include "render/brdf/ward.hpp"
#include "spectral/error.hpp"

using namespace spax;

namespace {

Vec3 direction(const BtfDirection& d) { return spherical_direction(d.theta, d.phi); }

// A small analytic BTF: Lambert + isotropic Ward, colour and roughness varying over the texels.
BtfSource analytic_btf(std::size_t bands, std::vector<float>& all) {
  BtfSource s;
  s.width = 20, s.height = 16, s.block = 37;
  const std::vector<BtfDirection> dome = dome1_directions();
  s.views.assign(dome.begin(), dome.begin() + 19), s.lights.assign(dome.begin(), dome.begin() + 19);
  s.colour_model = bands == 3 ? kColourModelLogYuv : spectral_colour_model(bands);
  for (std::size_t b = 0; b < bands; ++b) s.channel_names.push_back(bands == 3 ? std::string(1, "RGB"[b]) : std::to_string(400 + 50 * b));
  const std::size_t rows = 19 * 19, texels = s.width * s.height;
  all.resize(texels * rows * bands);
  for (std::size_t t = 0; t < texels; ++t) {
    const double x = static_cast<double>(t % s.width) / static_cast<double>(s.width), y = static_cast<double>(t / s.width) / static_cast<double>(s.height);
    const WardLobe lobe{0.1 + 0.2 * x, 0.1 + 0.2 * x};
    for (std::size_t v = 0; v < 19; ++v)
      for (std::size_t l = 0; l < 19; ++l) {
        const Vec3 o = direction(s.views[v]), i = direction(s.lights[l]);
        for (std::size_t b = 0; b < bands; ++b) {
          const double kd = 0.2 + 0.5 * (b % 2 ? x : y) + 0.1 * static_cast<double>(b) / static_cast<double>(bands);
          all[(t * rows + v * 19 + l) * bands + b] = static_cast<float>(i.z() * (kd + 0.3 * M_PI * lobe.eval(i, o)));
        }
      }
  }
  s.read = [&all, rows, bands](std::size_t first, std::size_t count, std::vector<float>& out) {
    out.assign(all.begin() + static_cast<std::ptrdiff_t>(first * rows * bands), all.begin() + static_cast<std::ptrdiff_t>((first + count) * rows * bands));
  };
  return s;
}

double decoded_rel_rmse(const DfmfBtf& btf, const std::vector<float>& all) {
  const std::size_t n = btf.channel_names.size(), rows = btf.rows();
  double e2 = 0, t2 = 0;
  std::vector<float> v(n);
  for (std::size_t t = 0; t < btf.texels(); ++t)
    for (std::size_t r = 0; r < rows; ++r) {
      btf.decode(t, r / btf.lights.size(), r % btf.lights.size(), v.data());
      for (std::size_t c = 0; c < n; ++c) {
        const double truth = all[(t * rows + r) * n + c];
        e2 += (v[c] - truth) * (v[c] - truth), t2 += truth * truth;
      }
    }
  return std::sqrt(e2 / t2);
}

}  // namespace

TEST_CASE("Dome 1 sampling: 151 directions on ten rings up to 75°") {
  const auto d = dome1_directions();
  REQUIRE(d.size() == 151);
  CHECK(d[0].theta == 0);
  CHECK(d[1].theta == Approx(11 * M_PI / 180));
  CHECK(d[1].phi == Approx(15 * M_PI / 180));
  CHECK(d.back().theta == Approx(75 * M_PI / 180));
  CHECK(d.back().phi == Approx(345 * M_PI / 180));
}

TEST_CASE("DFMF decorrelation of many samples into channel columns equals one at a time, and names the first that is not finite") {
  for (const std::size_t n : {std::size_t(3), std::size_t(11)}) {
    const int model = n == 3 ? kColourModelLogYuv : spectral_colour_model(n);
    const std::size_t rows = 600;  // more than one of the spectral path's chunks
    std::vector<float> values(rows * n);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(0.01 + 0.9 * std::fmod(0.618 * static_cast<double>(i), 1.0));
    values[5 * n] = 0, values[5 * n + 1] = 0;  // a dark sample
    std::vector<std::vector<float>> columns(n, std::vector<float>(rows));
    std::vector<float*> out;
    for (auto& c : columns) out.push_back(c.data());
    CHECK(decorrelate_rows(model, values.data(), rows, n, out.data()) == rows);
    std::vector<float> one(n);
    float worst = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      decorrelate(model, &values[r * n], n, one.data());
      for (std::size_t c = 0; c < n; ++c) worst = std::max(worst, std::abs(columns[c][r] - one[c]) / std::max(1.0f, std::abs(one[c])));
    }
    CHECK(worst < 1e-6f);
    values[417 * n + n - 1] = std::nanf("");
    CHECK(decorrelate_rows(model, values.data(), rows, n, out.data()) == 417);
    values[417 * n + n - 1] = std::numeric_limits<float>::infinity();
    CHECK(decorrelate_rows(model, values.data(), rows, n, out.data()) == 417);
  }
  // compress_dfmf names the texel and the pair.
  std::vector<float> all;
  BtfSource src = analytic_btf(5, all);
  all[(7 * 361 + 200) * 5 + 2] = std::nanf("");
  CHECK_THROWS_WITH(compress_dfmf(src), Catch::Contains("texel 7, direction pair 200 is not finite"));
}

TEST_CASE("DFMF decorrelation is exact both ways, and compression error falls with the components") {
  const float rgb[3] = {0.3f, 0.5f, 0.2f}, bands[5] = {0.1f, 0.4f, 0.35f, 0.2f, 0.05f};
  float c[5], back[5];
  decorrelate(kColourModelLogYuv, rgb, 3, c), recorrelate(kColourModelLogYuv, c, 3, back);
  for (int i = 0; i < 3; ++i) CHECK(back[i] == Approx(rgb[i]).margin(1e-5));
  decorrelate(spectral_colour_model(5), bands, 5, c), recorrelate(spectral_colour_model(5), c, 5, back);
  for (int i = 0; i < 5; ++i) CHECK(back[i] == Approx(bands[i]).margin(1e-6));
  CHECK_THROWS_AS(decorrelate(kColourModelLogYuv, bands, 5, c), InputError);

  for (std::size_t nb : {std::size_t(3), std::size_t(5)}) {
    std::vector<float> all;
    const BtfSource src = analytic_btf(nb, all);
    double previous = 1;
    for (std::size_t k : {1, 4, 16}) {
      DfmfOptions o;
      o.components = k;
      const DfmfCompression z = compress_dfmf(src, o);
      z.btf.validate("test");
      const double e = decoded_rel_rmse(z.btf, all);
      WARN(nb << " channels, " << k << " components: decoded relative RMSE " << e);
      CHECK(e < previous);
      previous = e;
    }
    CHECK(previous < 0.01);
    DfmfOptions o;
    o.components = 32, o.error_target = 0.01;
    const DfmfCompression z = compress_dfmf(src, o);
    for (std::size_t c = 0; c < nb; ++c) {
      CHECK(z.channel_error[c] <= 0.01);
      CHECK(z.btf.channels[c].S.size() < 32);
    }
  }
}

TEST_CASE("the decoded error of cutting a DFMF's components is the cut singular values' share") {
  // Colour model none, one channel, U with orthonormal columns and SxV with orthogonal columns of
  // norms s_j: the decoded matrix U SxVᵀ has ‖·‖² = Σ s_j², and keeping k components leaves
  // √(Σ_{j>k} s_j² / Σ s_j²). Few enough rows and texels that every pair is on the sampling grid.
  DfmfBtf b;
  b.width = 12, b.height = 10;
  const std::vector<BtfDirection> dome = dome1_directions();
  b.views.assign(dome.begin(), dome.begin() + 13), b.lights.assign(dome.begin(), dome.begin() + 13);  // 169 rows
  b.colour_model = kColourModelNone, b.channel_names = {"550"};
  const Eigen::Index k = 6, rows = static_cast<Eigen::Index>(b.rows()), texels = static_cast<Eigen::Index>(b.texels());
  const Eigen::VectorXf s = (Eigen::VectorXf(k) << 9, 5, 3, 2, 1, 0.5).finished();
  Eigen::MatrixXf u = Eigen::MatrixXf::Random(rows, k), v = Eigen::MatrixXf::Random(texels, k);
  DfmfChannel c;
  c.S = s;
  c.U = Eigen::HouseholderQR<Eigen::MatrixXf>(u).householderQ() * Eigen::MatrixXf::Identity(rows, k);
  c.SxV = (Eigen::HouseholderQR<Eigen::MatrixXf>(v).householderQ() * Eigen::MatrixXf::Identity(texels, k)) * s.asDiagonal();
  b.channels = {c};
  const double all = s.squaredNorm();
  for (std::size_t keep : {1, 3, 5}) {
    const double cut = s.tail(k - static_cast<Eigen::Index>(keep)).squaredNorm();
    CHECK(truncated_decode_error(b, keep) == Approx(std::sqrt(cut / all)).epsilon(1e-4));
  }
  CHECK(truncated_decode_error(b, 6) == 0);
  CHECK(truncated_decode_error(b, 100) == 0);
}
