#include "fit/scan/object_scan.hpp"

#include <algorithm>

#include "fit/samples/object_sample_store.hpp"
#include "fit/svbrdf/svbrdf_material.hpp"
#include "spectral/error.hpp"
#include "spectral/stage_clock.hpp"

namespace spax {

HeightRaster atlas_raster(std::size_t width, std::size_t height, double pitch_mm) {
  HeightRaster r;
  r.width = width, r.height = height, r.pitch_mm = pitch_mm;
  r.height_mm.assign(width * height, 0.0f), r.confidence.assign(width * height, 1.0f);
  return r;
}

ScanResult scan_object(const Capture& nominal, const FrameReader& read, const ScanOptions& o) {
  auto report = [&](const std::string& stage, double f) {
    if (o.progress) o.progress(stage, f);
  };
  ScanResult r;
  StageClock clock;
  ObjectGeometryOptions g = o.object_geometry;
  g.calibrate_device = o.calibrate_device, g.geometry = o.geometry, g.share = o.share, g.progress = o.progress, g.mesh = true;
  r.object = reconstruct_object(nominal, read, g);
  r.seconds["geometry"] = clock.lap();
  const ObjectGeometry& shape = *r.object;
  const Capture& capture = shape.capture;
  const TextureAtlas& atlas = *shape.atlas;
  r.geometry = shape.cloud;
  r.geometry.raster = atlas_raster(atlas.width, atlas.height, atlas.pitch_mm);
  r.geometry.point_count = shape.cloud.points.size();

  const CaptureCalibration calibration = calibrate_for_scan(capture, read, o, r);
  clock.lap();

  report("samples", 0);
  const AtlasSurface surface = atlas_surface(atlas);
  r.surface_texels = static_cast<std::size_t>(std::count(surface.on_surface.begin(), surface.on_surface.end(), 1));
  const MeshRayCaster caster(shape.mesh->mesh);  // the closed mesh, not the atlas's copy split at seams
  auto fitted = [&](const CalibratedFrame& f) { return !o.hold_out || !o.hold_out(f); };
  if (o.hold_out) r.held_out = build_object_sample_store(capture, calibration, caster, surface, o.hold_out);
  for (const CalibratedFrame& f : calibration.frames) r.frames += f.calibrated && f.pattern < 0 && fitted(f);
  const std::size_t rows = o.dichromatic || o.btf ? atlas.height : std::clamp<std::size_t>(o.tile_texels / std::max<std::size_t>(atlas.width, 1), 1, atlas.height);
  TiledSamples tiled = cached_tiles(atlas.width, atlas.height, rows, [&](std::size_t begin, std::size_t end) {
    return build_object_sample_store(capture, calibration, caster, surface, fitted, begin, end);
  }, r);
  r.tiles = tiled.tiles();
  r.bands = tiled.build(0, std::min(tiled.rows_per_tile, std::size_t{atlas.height}))->bands;
  tiled.bands = r.bands;
  r.seconds["samples"] = clock.lap();

  // Texels on no face (gutters, unused space) have no samples: the nearest fitted texel's values,
  // so bilinear filtering at a chart's edge reads its own chart's appearance, not black.
  if (!fit_samples(r, tiled, r.geometry.raster, capture, o, clock)) return r;
  r.material.mesh = std::make_shared<const TriangleMesh>(atlas.mesh);
  r.material.name = "scan of an object on " + capture.device;
  r.material.metadata["source"] = "spax scan";
  r.seconds["material"] = clock.lap();
  return r;
}

}  // namespace spax
