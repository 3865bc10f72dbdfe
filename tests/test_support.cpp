#include "test_support.hpp"

#include <catch2/catch.hpp>

#include "render/material/svbrdf_ward.hpp"
#include "render/scene/renderer.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace spax::test {

std::filesystem::path source_path(const std::string& relative) { return std::filesystem::path(SPAX_SOURCE_DIR) / relative; }

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "spax-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

void check_same_svbrdf(const SvbrdfWard& a, const SvbrdfWard& b) {
  CHECK(a.kd == b.kd);
  CHECK(a.ks == b.ks);
  CHECK(a.alpha_x == b.alpha_x);
  CHECK(a.alpha_y == b.alpha_y);
  CHECK(a.phi == b.phi);
  CHECK(a.f0 == b.f0);
  CHECK(a.normal == b.normal);
  CHECK(a.grid() == b.grid());
  CHECK(a.variant() == b.variant());
  CHECK(a.fresnel() == b.fresnel());
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::pair<double, std::size_t> worst_relative_difference(const RenderResult& a, const RenderResult& b) {
  double worst = 0;
  std::size_t lit = 0;
  for (std::size_t p = 0; p < a.xyz.size(); ++p) {
    const double scale = b.xyz[p].cast<double>().norm();
    if (scale < 1e-6) continue;
    ++lit;
    worst = std::max(worst, (a.xyz[p] - b.xyz[p]).cast<double>().norm() / scale);
  }
  return {worst, lit};
}

}  // namespace spax::test
