#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include <Eigen/Core>

#include "formats/measured/bonn_btf.hpp"
#include "spectral/error.hpp"
#include "test_support.hpp"

using namespace spax;

namespace {

DfmfBtf random_btf() {
  DfmfBtf b;
  b.width = 5, b.height = 3, b.ppmm = 2.5f, b.colour_model = kColourModelLogYuv, b.channel_names = {"R", "G", "B"};
  const auto dome = dome1_directions();
  b.views.assign(dome.begin(), dome.begin() + 7), b.lights.assign(dome.begin() + 1, dome.begin() + 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int c = 0; c < 3; ++c) {
    DfmfChannel f;
    const int k = 2 + c;
    f.S = Eigen::VectorXf::NullaryExpr(k, [&] { return std::abs(u(rng)); });
    f.U = Eigen::MatrixXf::NullaryExpr(28, k, [&] { return u(rng); });
    f.SxV = Eigen::MatrixXf::NullaryExpr(15, k, [&] { return u(rng); });
    b.channels.push_back(f);
  }
  return b;
}

// An independent reader of REFERENCE.md §6's layout: the value of channel c at (view v, light l,
// texel t) straight from the bytes, without spax's reader.
struct Raw {
  std::string b;
  std::size_t p = 0;
  template <typename T> T get() { T v; std::memcpy(&v, b.data() + p, sizeof(T)); p += sizeof(T); return v; }
};
float half_to_float(std::uint16_t h) {
  const int s = h >> 15, e = (h >> 10) & 31, m = h & 1023;
  const float v = e == 0 ? std::ldexp(static_cast<float>(m), -24) : std::ldexp(static_cast<float>(m + 1024), e - 25);
  return s ? -v : v;
}
float independent_value(const std::string& bytes, std::size_t c, std::size_t v, std::size_t l, std::size_t t) {
  Raw r{bytes, 10};
  const std::uint32_t header = r.get<std::uint32_t>();
  r.p = 10 + header;
  const std::uint32_t nv = r.get<std::uint32_t>();
  std::uint32_t nl = 0;
  for (std::uint32_t i = 0; i < nv; ++i) { r.p += 8; nl = r.get<std::uint32_t>(); r.p += 8 * nl; }
  r.p += 8;                            // width, height
  const std::uint32_t rotations = r.get<std::uint32_t>();
  r.p += 36 * static_cast<std::size_t>(rotations);
  r.p += 4 + 4 + 12 + 36;              // components, model, mean, matrix
  for (std::size_t ch = 0;; ++ch) {
    const std::uint8_t size = r.get<std::uint8_t>();
    const std::uint32_t k = r.get<std::uint32_t>(), rows = r.get<std::uint32_t>(), cols = r.get<std::uint32_t>();
    auto at = [&](std::size_t index) {
      const std::size_t q = r.p + index * size;
      if (size == 2) { std::uint16_t h; std::memcpy(&h, bytes.data() + q, 2); return half_to_float(h); }
      float f; std::memcpy(&f, bytes.data() + q, 4); return f;
    };
    if (ch == c) {
      const std::size_t u0 = k, s0 = k + static_cast<std::size_t>(rows) * k, row = v * nl + l;
      float sum = 0;
      for (std::size_t j = 0; j < k; ++j) sum += at(u0 + row * k + j) * at(s0 + t * k + j);
      return sum;
    }
    r.p += static_cast<std::size_t>(k) * (1 + rows + cols) * size;
  }
}

}  // namespace

TEST_CASE("Bonn DFMF files: write then read is exact for f32 and for half, an independent decoder agrees, bad files are refused") {
  test::TempDir dir;
  const DfmfBtf b = random_btf();
  for (bool half : {false, true}) {
    const auto path = dir / (half ? "h.btf" : "f.btf");
    write_bonn_dfmf(path, b, half);
    const DfmfBtf back = read_bonn_btf(path);
    CHECK(back.width == 5);
    CHECK(back.height == 3);
    CHECK(back.ppmm == 2.5f);
    CHECK(back.channel_names == b.channel_names);
    CHECK(back.views.size() == 7);
    CHECK(back.lights.size() == 4);
    CHECK(back.views[3].theta == b.views[3].theta);
    CHECK(back.lights[2].phi == b.lights[2].phi);
    for (std::size_t c = 0; c < 3; ++c) {
      const DfmfChannel &x = b.channels[c], &y = back.channels[c];
      auto stored = [&](const Eigen::MatrixXf& m) { return half ? m.unaryExpr([](float v) { return static_cast<float>(Eigen::half(v)); }).eval() : m; };
      CHECK(y.U == stored(x.U));
      CHECK(y.SxV == stored(x.SxV));
    }
    std::ifstream f(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    for (std::size_t c = 0; c < 3; ++c)
      for (auto [v, l, t] : {std::tuple{0, 0, 0}, {6, 3, 14}, {2, 1, 7}}) {
        const float ours = back.channels[c].U.row(v * 4 + l).dot(back.channels[c].SxV.row(t));
        CHECK(independent_value(bytes, c, v, l, t) == Approx(ours).epsilon(1e-5).margin(1e-6));
      }
    // Truncated anywhere: a clear error, never a crash.
    for (std::size_t cut : {std::size_t(5), std::size_t(100), bytes.size() / 2, bytes.size() - 1}) {
      test::write_text(dir / "cut.btf", bytes.substr(0, cut));
      CHECK_THROWS_WITH(read_bonn_btf(dir / "cut.btf"), Catch::Matchers::Contains("cut.btf: at byte"));
    }
    std::string wrong = bytes;
    wrong[10] = static_cast<char>(wrong[10] + 1);  // the header size no longer matches the header
    test::write_text(dir / "wrong.btf", wrong);
    CHECK_THROWS_WITH(read_bonn_btf(dir / "wrong.btf"), Catch::Matchers::Contains("the header says it is"));
  }
  test::write_text(dir / "other.btf", "!PVF06FCR and more bytes after it");
  CHECK_THROWS_WITH(read_bonn_btf(dir / "other.btf"), Catch::Matchers::Contains("spax reads !DFMF08FCR"));
  DfmfBtf bad = random_btf();
  bad.channels[1].SxV(2, 1) = NAN;
  CHECK_THROWS_WITH(write_bonn_dfmf(dir / "nan.btf", bad), Catch::Matchers::Contains("not finite"));
  CHECK(!std::filesystem::exists(dir / "nan.btf"));
}

namespace {

template <typename T>
void put(std::string& s, T v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }

// An FMF file written byte by byte from btflib's layout (write_ubo_fmf): the common header
// (version 1: no cosine flag, XML or channel names, so RGB), the sampling, the size, no
// rotations, header version 2, the reduction method, a 2 × 1 height map, then one factorisation
// whose rows are (view · nL + light) · 3 + channel.
std::string fmf_file(std::uint32_t reduction, const Eigen::MatrixXf& U, const Eigen::MatrixXf& SxV, std::uint32_t nv, std::uint32_t nl, std::uint32_t w, std::uint32_t h) {
  std::string s = "!FMF12FCER", head;
  put(head, std::uint32_t{1});
  head += std::string(240, '\0');
  put(head, 1.0f);
  for (int i = 0; i < 3; ++i) put(head, 1.0f);
  put(s, static_cast<std::uint32_t>(head.size() + 4));
  s += head;
  put(s, nv);
  for (std::uint32_t v = 0; v < nv; ++v) {
    put(s, 0.1f * v), put(s, 0.0f), put(s, nl);
    for (std::uint32_t l = 0; l < nl; ++l) put(s, 0.2f * l), put(s, 1.0f);
  }
  put(s, w), put(s, h), put(s, std::uint32_t{0});
  put(s, std::uint8_t{2}), put(s, reduction), put(s, std::uint32_t{2}), put(s, std::uint32_t{1}), put(s, std::uint16_t{0}), put(s, std::uint16_t{0});
  const auto k = static_cast<std::uint32_t>(U.cols());
  put(s, k), put(s, std::uint8_t{4}), put(s, k), put(s, static_cast<std::uint32_t>(U.rows())), put(s, static_cast<std::uint32_t>(SxV.rows()));
  for (std::uint32_t j = 0; j < k; ++j) put(s, 1.0f);
  for (Eigen::Index r = 0; r < U.rows(); ++r)
    for (Eigen::Index j = 0; j < k; ++j) put(s, U(r, j));
  for (Eigen::Index r = 0; r < SxV.rows(); ++r)
    for (Eigen::Index j = 0; j < k; ++j) put(s, SxV(r, j));
  return s;
}

}  // namespace

TEST_CASE("Bonn FMF files decode exactly as their single factorisation, with and without log dynamic range") {
  test::TempDir dir;
  const std::uint32_t nv = 3, nl = 4, w = 3, h = 2, k = 2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.1f, 1.0f);
  const Eigen::MatrixXf U = Eigen::MatrixXf::NullaryExpr(nv * nl * 3, k, [&] { return u(rng); });
  const Eigen::MatrixXf SxV = Eigen::MatrixXf::NullaryExpr(w * h, k, [&] { return u(rng); });
  for (std::uint32_t reduction : {0u, 1u}) {
    const auto path = dir.path() / ("f" + std::to_string(reduction) + ".btf");
    std::ofstream(path, std::ios::binary) << fmf_file(reduction, U, SxV, nv, nl, w, h);
    const DfmfBtf b = read_bonn_btf(path);
    REQUIRE(b.channels.size() == 3);
    CHECK(b.channel_names == std::vector<std::string>{"R", "G", "B"});
    CHECK(b.views.size() == nv);
    CHECK(b.lights.size() == nl);
    float out[3];
    for (std::uint32_t t = 0; t < w * h; ++t)
      for (std::uint32_t v = 0; v < nv; ++v)
        for (std::uint32_t l = 0; l < nl; ++l) {
          b.decode(t, v, l, out);
          for (std::uint32_t c = 0; c < 3; ++c) {
            const float direct = U.row((v * nl + l) * 3 + c).dot(SxV.row(t));
            CHECK(out[c] == Approx(reduction ? std::exp(direct) - 1e-5f : direct).epsilon(1e-5));
          }
        }
    // Truncated anywhere past the header: an error naming the file and the byte.
    const std::string bytes = fmf_file(reduction, U, SxV, nv, nl, w, h);
    for (std::size_t cut : {bytes.size() - 1, bytes.size() - 40, std::size_t{400}}) {
      std::ofstream(dir.path() / "cut.btf", std::ios::binary) << bytes.substr(0, cut);
      CHECK_THROWS_WITH(read_bonn_btf(dir.path() / "cut.btf"), Catch::Contains("cut.btf: at byte"));
    }
  }
  // A DFMF file cannot hold the log channels as they are.
  std::ofstream(dir.path() / "log.btf", std::ios::binary) << fmf_file(1, U, SxV, nv, nl, w, h);
  CHECK_THROWS_WITH(write_bonn_dfmf(dir.path() / "out.btf", read_bonn_btf(dir.path() / "log.btf")), Catch::Contains("logarithmic"));
}
