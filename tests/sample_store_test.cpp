#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/svbrdf/photometric_stereo.hpp"
#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/texel_clustering.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "virtual_scan.hpp"

using namespace spax;

TEST_CASE("camera projection inverts camera rays, with radial distortion and the turntable") {
  const Capture c = tac7_capture_plan({});
  CaptureCamera cam = c.cameras[2];
  cam.k1 = -0.08, cam.k2 = 0.01;
  for (double theta : {0.0, 1.1}) {
    for (double x : {3.5, 20.25, 40.0, 61.75})
      for (double y : {2.0, 33.3, 60.5}) {
        const PixelRay ray = camera_ray(cam, x, y, theta);
        const Eigen::Vector3d point = ray.origin + 480.0 * ray.direction;
        const auto pixel = project_to_camera(cam, point, theta);
        REQUIRE(pixel);
        CHECK(pixel->x() == Approx(x).margin(1e-7));
        CHECK(pixel->y() == Approx(y).margin(1e-7));
      }
    const PixelRay ray = camera_ray(cam, 10, 10, theta);
    CHECK_FALSE(project_to_camera(cam, ray.origin - 100.0 * ray.direction, theta));  // behind the camera
  }
}

TEST_CASE("sample store and photometric stereo on the virtual tile: normals and albedo against the truth") {
  Tac7Options o;
  o.resolution = 128, o.turntable_steps = 2, o.white_leds = 12, o.filtered_leds = 0;
  const test::VirtualScan scan = test::virtual_scan(o);
  const Capture& c = scan.capture;
  const Material& tile = scan.truth;
  const FrameReader read = scan.reader();
  GeometryOptions go;
  go.pitch_mm = 1.0;
  const GeometryResult g = reconstruct_geometry(c, read, go);
  const CaptureCalibration cal = calibrate_capture(c, read);
  const SampleStore store = build_sample_store(c, cal, g.raster);
  REQUIRE(store.bands.size() == 1);
  std::size_t with_samples = 0;
  for (std::size_t t = 0; t < store.texels(); ++t) with_samples += store.of(t).size() >= 6;
  INFO(store.samples.size() << " samples; " << with_samples << " of " << store.texels() << " texels with at least 6");
  CHECK(with_samples > store.texels() / 2);

  // A tile of rows holds exactly the whole store's samples of those rows.
  const std::size_t row_begin = 37, row_end = 81;
  const SampleStore rows = build_sample_store(c, cal, g.raster, {}, row_begin, row_end);
  REQUIRE(rows.width == store.width);
  REQUIRE(rows.height == row_end - row_begin);
  std::size_t differ = 0;
  for (std::size_t t = 0; t < rows.texels(); ++t) {
    const auto a = rows.of(t), b = store.of(row_begin * store.width + t);
    differ += a.size() != b.size();
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) differ += a[k].value != b[k].value || a[k].wi != b[k].wi || a[k].band != b[k].band;
  }
  CHECK(differ == 0);

  // Frames spilled to a scratch file as they are calibrated (nothing of it left in the folder),
  // read back per tile: the same samples, bit for bit, and no pixels left in memory.
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "spax_spill_test";
  std::filesystem::remove_all(scratch), std::filesystem::create_directories(scratch);
  CalibrationOptions spilling;
  spilling.spill = std::make_shared<FrameSpill>(scratch);
  spilling.pattern_pixels = false;
  const CaptureCalibration spilled = calibrate_capture(c, read, {}, spilling);
  CHECK(std::filesystem::is_empty(scratch));
  std::size_t in_memory = 0, lit = 0;
  for (const CalibratedFrame& f : spilled.frames) in_memory += f.value.size(), lit += f.calibrated;
  CHECK(in_memory == 0);
  CHECK(spilling.spill->bytes() == lit * 9 * std::size_t(c.cameras[0].width) * c.cameras[0].height);  // value, variance, flags
  const SampleStore from_disk = build_sample_store(c, spilled, g.raster, {}, row_begin, row_end);
  REQUIRE(from_disk.samples.size() == rows.samples.size());
  CHECK(from_disk.offsets == rows.offsets);
  std::size_t unequal = 0;  // field by field (a Sample has padding bytes)
  for (std::size_t k = 0; k < rows.samples.size(); ++k) {
    const Sample &a = from_disk.samples[k], &b = rows.samples[k];
    unequal += a.wi != b.wi || a.wo != b.wo || std::memcmp(&a.value, &b.value, sizeof(float)) != 0 || std::memcmp(&a.weight, &b.weight, sizeof(float)) != 0 || a.band != b.band;
  }
  CHECK(unequal == 0);
  std::filesystem::remove_all(scratch);

  const PhotometricNormals ps = photometric_stereo(store, 0);
  // Truth: the heightfield's normal at each texel (the tile's normal maps are flat where it is diffuse).
  std::vector<double> errors;
  const Heightfield& hf = tile.heightfield;
  for (std::size_t t = 0; t < store.texels(); ++t) {
    if (!ps.solved[t] || g.raster.confidence[t] < 0.5) continue;
    const double hx = g.raster.origin_x_mm + (t % g.raster.width) * g.raster.pitch_mm + 0.5 * hf.extent_x();
    const double hy = g.raster.origin_y_mm + (t / g.raster.width) * g.raster.pitch_mm + 0.5 * hf.extent_y();
    const double u = hx / hf.pitch(), v = hy / hf.pitch();
    if (u < 2 || v < 2 || u > hf.width() - 3.0 || v > hf.height() - 3.0) continue;
    const Vec3 n = hf.normal_at(u, v);
    errors.push_back(std::acos(std::clamp(static_cast<double>(ps.normal[t].cast<double>().dot(n)), -1.0, 1.0)) * 180 / M_PI);
  }
  std::sort(errors.begin(), errors.end());
  INFO("photometric stereo over " << errors.size() << " texels: median normal error " << errors[errors.size() / 2] << "°, 90th percentile "
                                  << errors[errors.size() * 9 / 10] << "°");
  CHECK(errors.size() > store.texels() / 2);
  CHECK(errors[errors.size() / 2] < 3.0);

  // Clusters on (albedo, the largest excess over the Lambertian fit relative to it) against the
  // tile's own regions: how much of each cluster is one region.
  std::vector<float> features;
  std::vector<std::uint8_t> valid(store.texels(), 0);
  for (std::size_t t = 0; t < store.texels(); ++t) {
    double excess = 0;
    for (const Sample& s : store.of(t)) excess = std::max(excess, static_cast<double>((s.value - ps.albedo[t] * ps.normal[t].dot(s.wi)) / std::max(ps.albedo[t], 1e-3f)));
    features.push_back(ps.albedo[t]), features.push_back(static_cast<float>(std::log1p(std::max(excess, 0.0))));
    valid[t] = ps.solved[t] && g.raster.confidence[t] >= 0.5;
  }
  const std::size_t k = std::clamp<std::size_t>(tile.region_names.size(), 1, 64);  // bounded: GCC 12 warns on k + 1 otherwise
  const TexelClusters clusters = cluster_texels(features, 2, valid, k);
  std::vector<std::vector<std::size_t>> counts(k, std::vector<std::size_t>(k + 1, 0));
  for (std::size_t t = 0; t < store.texels(); ++t) {
    if (clusters.label[t] < 0) continue;
    const double hx = g.raster.origin_x_mm + (t % g.raster.width) * g.raster.pitch_mm + 0.5 * hf.extent_x();
    const double hy = g.raster.origin_y_mm + (t / g.raster.width) * g.raster.pitch_mm + 0.5 * hf.extent_y();
    const std::size_t tx = std::min<std::size_t>(static_cast<std::size_t>(std::lround(hx / hf.pitch())), hf.width() - 1);
    const std::size_t ty = std::min<std::size_t>(static_cast<std::size_t>(std::lround(hy / hf.pitch())), hf.height() - 1);
    ++counts[static_cast<std::size_t>(clusters.label[t])][std::min<std::size_t>(tile.regions[ty * hf.width() + tx], k)];
  }
  std::size_t majority = 0, total = 0;
  for (const auto& row : counts) majority += *std::max_element(row.begin(), row.end()), total += std::accumulate(row.begin(), row.end(), std::size_t(0));
  WARN("k-means into " << k << " clusters: " << 100.0 * majority / total << " % of texels in their cluster's majority region");
  CHECK(majority > total / 2);
}
