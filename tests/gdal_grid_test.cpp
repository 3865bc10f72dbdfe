// spax's Delaunay-linear gridding against GDAL's `gdal_grid -a linear` (Debian gdal-bin, installed
// by scripts/setup as a baseline) on the same points.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/geometry/height_comparison.hpp"
#include "formats/base/text_lines.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "test_support.hpp"
#include "virtual_scan.hpp"

using namespace spax;

namespace {

// gdal_grid -a linear over the same square raster as grid_heights (cell centres at origin +
// i·pitch); returns heights in spax's row order (row 0 at the smallest y).
std::vector<double> gdal_linear(const std::vector<Eigen::Vector3d>& points, const HeightRaster& like, const test::TempDir& dir) {
  {
    std::ofstream csv(dir / "points.csv");
    csv.precision(17);
    csv << "x,y,z\n";
    for (const auto& p : points) csv << p.x() << "," << p.y() << "," << p.z() << "\n";
    std::ofstream vrt(dir / "points.vrt");
    vrt << "<OGRVRTDataSource><OGRVRTLayer name=\"points\"><SrcDataSource>" << (dir / "points.csv").string()
        << "</SrcDataSource><GeometryType>wkbPoint</GeometryType><GeometryField encoding=\"PointFromColumns\" x=\"x\" y=\"y\" z=\"z\"/>"
           "</OGRVRTLayer></OGRVRTDataSource>\n";
  }
  const double lo = like.origin_x_mm - 0.5 * like.pitch_mm, hi = lo + like.pitch_mm * static_cast<double>(like.width);
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "gdal_grid -q -a linear -txe " << lo << " " << hi << " -tye " << lo << " " << hi << " -outsize " << like.width << " " << like.height
      << " -ot Float64 -of GTiff -l points " << (dir / "points.vrt").string() << " " << (dir / "grid.tif").string() << " && gdal_translate -q -of AAIGrid "
      << (dir / "grid.tif").string() << " " << (dir / "grid.asc").string();
  REQUIRE(std::system(cmd.str().c_str()) == 0);
  std::istringstream in(detail::read_text_file(dir / "grid.asc"));
  std::string key;
  double value;
  for (int k = 0; k < 5; ++k) in >> key >> value;  // ncols nrows xllcorner yllcorner cellsize
  std::vector<double> rows(like.width * like.height);
  for (std::size_t r = 0; r < like.height; ++r)  // AAIGrid: north (largest y) first
    for (std::size_t c = 0; c < like.width; ++c) in >> rows[(like.height - 1 - r) * like.width + c];
  REQUIRE(in);
  return rows;
}

}  // namespace

TEST_CASE("gridding: spax and gdal_grid -a linear agree within 1e-6 mm on a plane") {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-60, 60);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3000; ++i) {
    const double x = u(rng), y = u(rng);
    points.emplace_back(x, y, 6 + 0.05 * x - 0.03 * y);
  }
  const HeightRaster ours = grid_heights(points, 1.0, 120);
  test::TempDir dir;
  const std::vector<double> gdal = gdal_linear(points, ours, dir);
  double worst = 0;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < gdal.size(); ++i) {
    if (ours.confidence[i] <= 0) continue;  // outside the hull each fills differently
    worst = std::max(worst, std::abs(ours.height_mm[i] - gdal[i])), ++compared;
  }
  INFO(compared << " cells, worst difference " << worst << " mm");
  CHECK(compared > 13000);
  CHECK(worst < 1e-6);
}

TEST_CASE("gridding: spax and gdal_grid -a linear on the virtual tile's points, each against the truth") {
  Tac7Options o;
  o.resolution = 128, o.turntable_steps = 2, o.white_leds = 1, o.filtered_leds = 0;
  const test::VirtualScan s = test::virtual_scan(o);
  const Material& tile = s.truth;
  const GeometryResult g = reconstruct_geometry(s.capture, s.reader());
  std::vector<Eigen::Vector3d> points;
  for (const SurfacePoint& p : g.points) points.push_back(p.position);
  test::TempDir dir;
  const std::vector<double> gdal = gdal_linear(points, g.raster, dir);
  HeightRaster theirs = g.raster;
  double sum2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < gdal.size(); ++i) {
    theirs.height_mm[i] = static_cast<float>(gdal[i]);
    if (g.raster.confidence[i] > 0.5) sum2 += std::pow(gdal[i] - g.raster.height_mm[i], 2), ++n;
  }
  const HeightComparison ours_e = compare_heights(g.raster, tile.heightfield), gdal_e = compare_heights(theirs, tile.heightfield);
  INFO("height RMSE against the truth: spax " << ours_e.rmse_mm << " mm, gdal_grid " << gdal_e.rmse_mm << " mm; RMS difference "
                                             << std::sqrt(sum2 / n) << " mm over " << n << " cells");
  CHECK(ours_e.rmse_mm < 0.1);
  CHECK(std::abs(ours_e.rmse_mm - gdal_e.rmse_mm) < 0.005);  // the same method; only cocircular diagonals differ
}
