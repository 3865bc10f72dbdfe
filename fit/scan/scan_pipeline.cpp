#include "fit/scan/scan_pipeline.hpp"

#include <algorithm>
#include <memory>

#include "fit/dichromatic/dichromatic_material.hpp"
#include "fit/scan/object_scan.hpp"
#include "fit/svbrdf/svbrdf_material.hpp"
#include "spectral/error.hpp"
#include "spectral/stage_clock.hpp"

namespace spax {

TiledSamples cached_tiles(std::size_t width, std::size_t height, std::size_t rows_per_tile,
                          std::function<SampleStore(std::size_t, std::size_t)> build, ScanResult& r) {
  TiledSamples tiled;
  tiled.width = width, tiled.height = height, tiled.rows_per_tile = rows_per_tile;
  struct Cache {
    std::pair<std::size_t, std::size_t> rows{0, 0};
    std::shared_ptr<const SampleStore> store;
    std::vector<char> counted;
  };
  auto cache = std::make_shared<Cache>();
  cache->counted.assign(tiled.tiles(), 0);
  tiled.build = [cache, build = std::move(build), rows_per_tile, &r](std::size_t begin, std::size_t end) {
    if (!cache->store || cache->rows != std::pair{begin, end}) {
      cache->store.reset();  // at most one tile in memory
      cache->store = std::make_shared<const SampleStore>(build(begin, end));
      cache->rows = {begin, end};
      if (!cache->counted[begin / rows_per_tile]) {
        cache->counted[begin / rows_per_tile] = 1, r.samples += cache->store->samples.size();
        r.largest_tile_samples = std::max(r.largest_tile_samples, cache->store->samples.size());
      }
    }
    return cache->store;
  };
  return tiled;
}

CaptureCalibration calibrate_for_scan(const Capture& capture, const FrameReader& read, const ScanOptions& o, ScanResult& r) {
  StageClock clock;
  CalibrationOptions calibration_options;
  calibration_options.pattern_pixels = false;  // the geometry decoded them
  if (!o.scratch_folder.empty()) calibration_options.spill = std::make_shared<FrameSpill>(o.scratch_folder);
  CaptureCalibration calibration = calibrate_capture(capture, read, [&](double f) {
    if (o.progress) o.progress("calibration", f);
  }, calibration_options);
  if (calibration_options.spill) r.spilled_bytes = calibration_options.spill->bytes();
  r.seconds["calibration"] = clock.lap();
  return calibration;
}

bool fit_samples(ScanResult& r, TiledSamples& tiled, const HeightRaster& raster, const Capture& capture, const ScanOptions& o, StageClock& clock) {
  auto report = [&](const std::string& stage, double f) {
    if (o.progress) o.progress(stage, f);
  };
  if (o.btf) {
    report("btf", 0);
    std::shared_ptr<const SampleStore> store = tiled.build(0, raster.height);
    const std::size_t texels = raster.width * raster.height;
    r.fit.width = raster.width, r.fit.height = raster.height, r.fit.bands = store->bands.size();
    r.fit.flag.resize(texels);
    for (std::size_t t = 0; t < texels; ++t) r.fit.flag[t] = store->offsets[t + 1] > store->offsets[t] ? kTexelFitted : kTexelUnseen;
    r.fit.rel_rms.assign(texels, 0.0f), r.fit.iterations.assign(texels, 0), r.fit.cluster.assign(texels, -1);
    const Heightfield surface(raster.width, raster.height, raster.pitch_mm, raster.height_mm);
    if (o.keep_store) r.store = store;
    tiled.build = {};  // the cached tile too
    BtfScanOptions btf_options = o.btf_options;
    btf_options.dfmf.share = o.share;
    r.btf = scan_btf(*store, surface, btf_options, [&](double f) { report("btf", f); });
    store.reset();
    r.seconds["btf"] = clock.lap();
    std::vector<std::uint8_t> seen(texels);
    for (std::size_t t = 0; t < texels; ++t) seen[t] = r.fit.flag[t] == kTexelFitted;
    r.material = btf_material(r.btf.compression.btf, raster, band_sensitivities(capture, r.bands, o.grid), o.grid, &seen);
    r.material.metadata["model"] = "btf-dfmf";
  } else if (o.dichromatic) {
    report("fit", 0);
    const SampleStore& store = *tiled.build(0, raster.height);
    r.fit.width = raster.width, r.fit.height = raster.height, r.fit.bands = store.bands.size();
    r.material = dichromatic_material(store, raster, band_sensitivities(capture, r.bands, o.grid), o.grid, r.fit.flag);
    const std::size_t texels = raster.width * raster.height;
    r.fit.rel_rms.assign(texels, 0.0f), r.fit.iterations.assign(texels, 0), r.fit.cluster.assign(texels, -1);
    r.seconds["fit"] = clock.lap();
    r.material.metadata["model"] = "dichromatic blinn-phong";
  } else {
    r.fit = fit_svbrdf(tiled, o.fit, [&](std::size_t done, std::size_t total) { report("fit", static_cast<double>(done) / static_cast<double>(total)); },
                       o.checkpoint, o.share);
    r.seconds["fit"] = clock.lap();
    tiled.build = {};
    if (!r.fit.tiles_left.empty()) return false;
    r.material = svbrdf_material(r.fit, raster, band_sensitivities(capture, r.bands, o.grid), o.fit.ward, o.grid, o.fill_outliers);
    r.material.metadata["model"] = ward_variant_name(o.fit.ward.variant) + (o.fit.ward.fresnel ? " + schlick" : "");
  }
  return true;
}

ScanResult scan_capture(const Capture& nominal, const FrameReader& read, const ScanOptions& o) {
  if (o.object) return scan_object(nominal, read, o);
  auto report = [&](const std::string& stage, double f) {
    if (o.progress) o.progress(stage, f);
  };
  ScanResult r;
  StageClock clock;
  if (o.calibrate_device && !nominal.markers.empty()) {
    DeviceCalibrationOptions device_options;
    device_options.progress = [&](double f) { report("device calibration", f); };
    r.device = calibrate_device(nominal, read, device_options);
    r.seconds["device_calibration"] = clock.lap();
  }
  const Capture& capture = r.device ? r.device->capture : nominal;
  report("geometry", 0);
  GeometryOptions geometry = o.geometry;
  geometry.keep_points = false;  // the raster is what the scan uses
  r.geometry = reconstruct_geometry(capture, read, geometry, o.share);
  r.seconds["geometry"] = clock.lap();
  const CaptureCalibration calibration = calibrate_for_scan(capture, read, o, r);
  clock.lap();

  report("samples", 0);
  const HeightRaster& raster = r.geometry.raster;
  auto fitted = [&](const CalibratedFrame& f) { return !o.hold_out || !o.hold_out(f); };
  if (o.hold_out) r.held_out = build_sample_store(capture, calibration, raster, o.hold_out);
  for (const CalibratedFrame& f : calibration.frames) r.frames += f.calibrated && f.pattern < 0 && fitted(f);
  const std::size_t rows = o.dichromatic || o.btf ? raster.height : std::clamp<std::size_t>(o.tile_texels / std::max<std::size_t>(raster.width, 1), 1, raster.height);
  TiledSamples tiled = cached_tiles(raster.width, raster.height, rows, [&](std::size_t begin, std::size_t end) {
    return build_sample_store(capture, calibration, raster, fitted, begin, end);
  }, r);
  r.tiles = tiled.tiles();
  r.bands = tiled.build(0, std::min(tiled.rows_per_tile, raster.height))->bands;
  tiled.bands = r.bands;
  r.seconds["samples"] = clock.lap();

  if (!fit_samples(r, tiled, raster, capture, o, clock)) return r;  // a shard: the other tiles are other runs' (ScanResult::complete)
  r.material.name = "scan of " + capture.device;
  r.material.metadata["source"] = "spax scan";
  r.seconds["material"] = clock.lap();
  return r;
}

}  // namespace spax
