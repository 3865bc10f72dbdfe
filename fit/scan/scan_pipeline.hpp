// `spax scan` as a library call: a capture → calibrated HDR frames → geometry → the sample store
// → the SVBRDF fit → a Material, with what each stage measured and how long it took.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "fit/btf/btf_scan.hpp"
#include "fit/frames/capture_calibration.hpp"
#include "fit/calibration/device_calibration.hpp"
#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/scan/object_geometry.hpp"
#include "fit/share/rank_share.hpp"
#include "spectral/stage_clock.hpp"
#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/svbrdf_fit.hpp"
#include "render/material/material.hpp"

namespace spax {

struct ScanOptions {
  // A capture whose manifest names holder markers is self-calibrated first (fit/calibration/device_calibration)
  // and scanned with the device so found; false trusts the manifest's geometry.
  bool calibrate_device = true;
  GeometryOptions geometry;
  SvbrdfFitOptions fit;
  bool dichromatic = false;  // the dichromatic (Blinn-Phong) backend instead of the Ward fit
  bool btf = false;          // the BTF backend (resampling, hole filling, DFMF) instead of a fit
  BtfScanOptions btf_options;
  bool keep_store = false;   // BTF backend: keep the whole sample store in ScanResult::store
  bool fill_outliers = false;  // Ward fit: texels agreeing with no neighbour filled from the nearest that does (svbrdf_material)
  // The Ward fit streams the sample store in tiles of about this many texels (whole rows): a
  // tile's samples (about 450 of 36 bytes per texel for the demo's capture) are what the memory
  // follows.
  std::size_t tile_texels = 16384;
  // A folder for the calibrated frames' scratch file (FrameSpill), read back per tile, so memory
  // does not grow with the capture; empty: the frames stay in memory.
  std::filesystem::path scratch_folder;
  FitCheckpoint checkpoint;  // finished tiles of an interrupted fit (Ward models)
  // The ranks of an MPI job, which share the geometry's views, the Ward fit's first two passes
  // (the third's tiles through `checkpoint`) and the BTF backend's SVD passes; the result is the
  // same for any rank count.
  RankShare share;
  WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);  // of the material's spectra
  // Frames for which this is true stay out of the fit; their samples are kept aside (ScanResult::held_out).
  std::function<bool(const CalibratedFrame&)> hold_out;
  std::function<void(const std::string& stage, double fraction)> progress;
  // A whole object's capture: its shape by fit/scan/object_geometry (these options, with
  // `calibrate_device`, `geometry` and `share` from above), its appearance fitted on the texels
  // of the mesh's atlas (fit/samples/object_sample_store); the Ward models only.
  bool object = false;
  ObjectGeometryOptions object_geometry;
};

struct ScanResult {
  Material material;
  std::optional<DeviceCalibration> device;  // when the scan calibrated the device first
  // For a flat sample the height raster; for an object the cloud, with `raster` a flat one of
  // the atlas's size and pitch (the material's texels).
  GeometryResult geometry;
  std::optional<ObjectGeometry> object;  // a whole object's shape (ScanOptions::object)
  std::size_t surface_texels = 0;        // texels on the surface (an object's atlas has gutters and unused space)
  SvbrdfFitResult fit;  // for the dichromatic and BTF backends, only the flags (the rest zero)
  BtfScanResult btf;    // the BTF backend's measurements
  std::shared_ptr<const SampleStore> store;  // with ScanOptions::keep_store
  SampleStore held_out;                  // empty without ScanOptions::hold_out
  std::vector<SampleBand> bands;         // of the fit's store
  std::size_t samples = 0, frames = 0;   // in the fit's store; calibrated lit frames used
  std::size_t tiles = 1, largest_tile_samples = 0;
  std::uint64_t spilled_bytes = 0;       // the calibrated frames' scratch file (ScanOptions::scratch_folder)
  std::map<std::string, double> seconds; // per stage: calibration, geometry, samples, fit, material
  // False when the fit left tiles to other runs (FitCheckpoint::assigned, fit.tiles_left): then
  // there is no material, and the finished tiles are in the checkpoint.
  bool complete() const { return fit.tiles_left.empty(); }
};

ScanResult scan_capture(const Capture& capture, const FrameReader& read, const ScanOptions& options);

// The capture's lit frames calibrated for a scan (pattern pixels dropped: the geometry decoded
// them; spilled to ScanOptions::scratch_folder when set), the spill's size and the stage's time in `result`.
CaptureCalibration calibrate_for_scan(const Capture& capture, const FrameReader& read, const ScanOptions& options, ScanResult& result);

// The chosen backend (BTF, dichromatic or the Ward fit) on the tiles of a raster's texels (a
// flat sample's heights, or an object's flat atlas raster), into result.fit, result.btf and
// result.material with its model's name; false when the fit left tiles to other runs (a shard).
// BTF and dichromatic take the whole store as one tile.
bool fit_samples(ScanResult& result, TiledSamples& tiled, const HeightRaster& raster, const Capture& capture, const ScanOptions& options, StageClock& clock);

// Tiles of whole rows of a width × height texel grid, built on demand by `build` and counted into
// `result` (samples, the largest tile) the first time each is built; the last one is kept, so a
// one-tile fit builds it once. `result` must outlive the tiles.
TiledSamples cached_tiles(std::size_t width, std::size_t height, std::size_t rows_per_tile,
                          std::function<SampleStore(std::size_t row_begin, std::size_t row_end)> build, ScanResult& result);

}  // namespace spax
