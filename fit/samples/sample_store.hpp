// The texel-major sample store: every calibrated lit frame projected onto the reconstructed
// heightfield, with visibility (the camera sees the texel) and shadowing (the light reaches it)
// by the heightfield, so that per-texel fits read their samples contiguously.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/frames/capture_calibration.hpp"
#include "fit/geometry/height_from_points.hpp"

namespace spax {

// What one sample measures: a light's band (white LED, or a filtered LED behind one filter).
struct SampleBand {
  std::string light_kind;  // "white" or "colour"
  std::string filter;      // empty for the white LEDs
  double centre_nm = 0;    // the band's SPD × filter × QE centroid
};

// One observation of a texel. Directions are unit vectors in the holder frame (z up), pointing
// away from the surface. value = π f(ωi, ωo) cos θi in the calibrated unit with the distance
// fall-off removed; for a Lambertian surface of reflectance ρ it is ρ cos θi (θi to the true
// normal, which the fit estimates).
struct Sample {
  Eigen::Vector3f wi, wo;
  float value, weight;  // weight = 1 / variance
  std::uint16_t band;
};

// The first band lit by white light (photometric stereo and lobe shapes use it), else band 0.
std::uint16_t white_band(const std::vector<SampleBand>& bands);

class SampleStore {
public:
  std::size_t width = 0, height = 0;  // texels = the raster's cells
  std::vector<SampleBand> bands;
  // Samples of texel t are samples[offsets[t] .. offsets[t + 1]).
  std::vector<std::uint64_t> offsets;
  std::vector<Sample> samples;

  std::size_t texels() const { return width * height; }
  std::span<const Sample> of(std::size_t texel) const {
    return {samples.data() + offsets[texel], samples.data() + offsets[texel + 1]};
  }
};

// Projects every calibrated lit frame of `calibration` onto `raster`. A sample is kept when the
// texel faces the camera and the light (by the raster's own normal, with a margin), the camera's
// pixel is unflagged, and neither the camera's nor the light's ray is blocked by the heightfield.
// `use`, when given, selects the frames (held-out frames stay out of a fit this way). Only the
// raster rows [row_begin, row_end) become texels (a tile; texel 0 is cell (0, row_begin)), while
// shadows and visibility still come from the whole raster.
SampleStore build_sample_store(const Capture& capture, const CaptureCalibration& calibration, const HeightRaster& raster,
                               const std::function<bool(const CalibratedFrame&)>& use = {}, std::size_t row_begin = 0,
                               std::size_t row_end = static_cast<std::size_t>(-1));

}  // namespace spax
