#include <catch2/catch.hpp>

#include "formats/base/atomic_file.hpp"
#include "formats/geometry/ply.hpp"
#include "spectral/error.hpp"
#include "test_support.hpp"

using namespace spax;

TEST_CASE("PLY: write → read is exact; truncated and foreign files are refused") {
  test::TempDir dir;
  std::vector<PlyPoint> points;
  for (int i = 0; i < 100; ++i) points.push_back({{i * 0.25f, -i * 1.5f, 3.0f + i}, i * 0.01f});
  write_file_atomically(dir.path() / "p.ply", ply_bytes(points, "test"));
  const std::vector<PlyPoint> back = read_ply(dir.path() / "p.ply");
  REQUIRE(back.size() == points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    CHECK(back[i].position == points[i].position);
    CHECK(back[i].quality == points[i].quality);
  }
  const std::string bytes = ply_bytes(points, "test");
  write_file_atomically(dir.path() / "cut.ply", bytes.substr(0, bytes.size() - 5));
  CHECK_THROWS_WITH(read_ply(dir.path() / "cut.ply"), Catch::Matchers::Contains("100 vertices declared but 1595 bytes"));
  write_file_atomically(dir.path() / "ascii.ply", "ply\nformat ascii 1.0\nend_header\n");
  CHECK_THROWS_WITH(read_ply(dir.path() / "ascii.ply"), Catch::Matchers::Contains("not a binary little-endian PLY"));
}
