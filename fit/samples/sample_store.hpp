// The texel-major sample store: every calibrated lit frame projected onto the reconstructed
// heightfield, with visibility (the camera sees the texel) and shadowing (the light reaches it)
// by the heightfield, so that per-texel fits read their samples contiguously.
#pragma once
#include <cstdint>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/frames/capture_calibration.hpp"
#include "fit/geometry/height_from_points.hpp"
#include "fit/samples/pixel_sample.hpp"
#include "render/device/capture_geometry.hpp"
#include "spectral/parallel.hpp"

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

// A calibrated lit frame with what a store needs of it, looked up once.
struct LitFrame {
  const CalibratedFrame* frame;
  const CaptureCamera* camera;
  std::uint16_t band;        // index into the store's bands
  std::size_t view, light;   // indices into LitFrames::sources: its camera's and its light's centre
  StepFrame step;
};
struct LitFrames {
  std::vector<LitFrame> frames;
  // The distinct device points the frames are seen and lit from, in the sample's frame at each
  // one's turntable step: (camera, step) and (light, step) once each, so visibility toward them
  // is computed once.
  std::vector<Eigen::Vector3d> sources;
  std::vector<char> camera_source;  // per source: a camera's centre (1) or a light's position (0)
};
// The calibrated lit frames `use` selects (all when empty), in order; a band (light kind, filter)
// not in `bands` yet is appended to it. InputError when there is none.
LitFrames lit_frames(const Capture& capture, const CaptureCalibration& calibration, const std::function<bool(const CalibratedFrame&)>& use,
                     std::vector<SampleBand>& bands);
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

// Each texel's samples moved into the store's one array (freed as they are copied).
void gather_samples(SampleStore& store, std::vector<std::vector<Sample>>& per_texel);

// A sample of a frame's value at a projected point, the light's (400 mm / d)² fall-off undone
// (the calibrated unit is for a light at kReferenceDistanceMm), weight 1 / variance.
inline Sample lit_sample(const Eigen::Vector3f& wi, const Eigen::Vector3f& wo, const PixelValue& pixel, double light_distance_mm, std::uint16_t band) {
  const double falloff = std::pow(light_distance_mm / kReferenceDistanceMm, 2);
  return {wi, wo, static_cast<float>(pixel.value * falloff), static_cast<float>(1.0 / (pixel.variance * falloff * falloff)), band};
}

// Every lit frame's samples of `texels` texels into `store`, frame by frame (a spilled frame is
// read back once per tile), each texel's in frame order: `sample_of(frame, pixels, t)` is texel
// t's sample of that frame, or nothing. `reserve`: room per texel, so no vector regrows (its
// doubling would be the tile's peak).
template <typename SampleOf>
void sample_lit_frames(const LitFrames& frames, std::size_t texels, std::size_t reserve, SampleOf&& sample_of, SampleStore& store) {
  std::vector<std::vector<Sample>> per_texel(texels);
  for (auto& v : per_texel) v.reserve(reserve);
  FramePixelBuffer buffer;
  for (const LitFrame& lf : frames.frames) {
    const FramePixels px = frame_pixels(*lf.frame, buffer);
    parallel_for(texels, [&](std::size_t b, std::size_t e) {
      for (std::size_t t = b; t < e; ++t)
        if (const std::optional<Sample> s = sample_of(lf, px, t)) per_texel[t].push_back(*s);
    });
  }
  gather_samples(store, per_texel);
}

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
