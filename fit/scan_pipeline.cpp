#include "fit/scan_pipeline.hpp"

#include <chrono>

#include "fit/dichromatic_material.hpp"
#include "fit/svbrdf_material.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

class StageClock {
public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

ScanResult scan_capture(const Capture& capture, const FrameReader& read, const ScanOptions& o) {
  auto report = [&](const std::string& stage, double f) {
    if (o.progress) o.progress(stage, f);
  };
  ScanResult r;
  StageClock clock;
  report("geometry", 0);
  r.geometry = reconstruct_geometry(capture, read, o.geometry);
  r.seconds["geometry"] = clock.lap();
  const CaptureCalibration calibration = calibrate_capture(capture, read, [&](double f) { report("calibration", f); });
  r.seconds["calibration"] = clock.lap();

  report("samples", 0);
  auto fitted = [&](const CalibratedFrame& f) { return !o.hold_out || !o.hold_out(f); };
  const SampleStore store = build_sample_store(capture, calibration, r.geometry.raster, fitted);
  if (o.hold_out) r.held_out = build_sample_store(capture, calibration, r.geometry.raster, o.hold_out);
  for (const CalibratedFrame& f : calibration.frames) r.frames += f.calibrated && f.pattern < 0 && fitted(f);
  r.samples = store.samples.size(), r.bands = store.bands;
  r.seconds["samples"] = clock.lap();

  if (o.dichromatic) {
    report("fit", 0);
    const HeightRaster& raster = r.geometry.raster;
    r.fit.width = raster.width, r.fit.height = raster.height, r.fit.bands = store.bands.size();
    r.material = dichromatic_material(store, raster, band_sensitivities(capture, store.bands, o.grid), o.grid, r.fit.flag);
    const std::size_t texels = raster.width * raster.height;
    r.fit.rel_rms.assign(texels, 0.0f), r.fit.iterations.assign(texels, 0), r.fit.cluster.assign(texels, -1);
    r.seconds["fit"] = clock.lap();
    r.material.metadata["model"] = "dichromatic blinn-phong";
  } else {
    r.fit = fit_svbrdf(store, o.fit, [&](std::size_t done, std::size_t total) { report("fit", static_cast<double>(done) / static_cast<double>(total)); });
    r.seconds["fit"] = clock.lap();
    r.material = svbrdf_material(r.fit, r.geometry.raster, band_sensitivities(capture, store.bands, o.grid), o.fit.ward, o.grid);
    r.material.metadata["model"] = ward_variant_name(o.fit.ward.variant) + (o.fit.ward.fresnel ? " + schlick" : "");
  }
  r.material.name = "scan of " + capture.device;
  r.material.metadata["source"] = "spax scan";
  r.seconds["material"] = clock.lap();
  return r;
}

}  // namespace spax
