// BTF resampling: each texel's irregular samples (fit/samples/sample_store.hpp), in the texel's surface
// frame, onto a regular sampling of view and light directions (render/material/btf_sampling.hpp) by
// Shepard's method with Gaussian radial weights whose width follows the local sample density,
// with a confidence per resampled pair interpolated alongside.
//
// A capture's samples come in views (one camera position: every light seen from the same ωo),
// so the interpolation is separable: within each captured view over its lights, then over the
// captured views. The white band carries the angular detail; each other band is resampled as
// its ratio to the white band's interpolant (chromaticity changes slowly with direction, and a
// filtered band has far fewer lights), then multiplied back.
#pragma once
#include <cstdint>
#include <vector>

#include "fit/samples/sample_store.hpp"
#include "render/material/btf_sampling.hpp"
#include "render/surface/heightfield.hpp"

namespace spax {

struct BtfResampleOptions {
  // Gaussian σ = bandwidth_scale × the distance (chordal, on the unit sphere) to the
  // `neighbours`-th nearest sample: wide where samples are sparse, narrow where dense.
  // k = 2, scale 0.5: where one sample is much nearer than the next, it dominates (a Dome
  // direction 1° from a captured view takes that view, not a blend with views 20° away).
  std::size_t neighbours = 2;
  double bandwidth_scale = 0.5;
  double min_bandwidth = 0.02;  // rad
  // Confidence falls with the distance to the nearest sample, over this scale (rad): about the
  // LED spacing of a TAC7 dome (20°), so a pair between two captured lights counts as measured
  // and one far from every captured view does not. (At 0.15 rad most measured pairs fell below
  // the hole-filling threshold and the filled BTF was worse: terracotta 18.6 % off the truth.)
  double coverage_scale = 0.35;
  // Samples at grazing angles count less: confidence 1 above cos θ = 0.5, 0 at cos θ = 0.087 (85°).
  double grazing_full = 0.5, grazing_zero = 0.087;
};

// A block of resampled texels: values ((t · rows + v · nL + l) · bands + b), in π f units (the
// sample value over cos θi), and confidence (t · rows + v · nL + l) in [0, 1].
struct ResampledBlock {
  std::size_t texels = 0, rows = 0, bands = 0;
  std::vector<float> values, confidence;
};

class BtfResampler {
public:
  // `store` holds the texels to resample (texel 0 = cell (0, store_row) of `surface`), `surface`
  // the heightfield whose frames the directions are given in (the material's).
  BtfResampler(const SampleStore& store, const Heightfield& surface, std::size_t store_row, std::vector<BtfDirection> views,
               std::vector<BtfDirection> lights, const BtfResampleOptions& options = {});

  std::size_t rows() const { return views_.size() * lights_.size(); }
  // Texels first … first + count − 1 of the store, on all cores.
  void resample(std::size_t first, std::size_t count, ResampledBlock& out) const;
  // One texel, into values (rows × bands) and confidence (rows).
  void resample_texel(std::size_t t, float* values, float* confidence) const;

private:
  const SampleStore& store_;
  const Heightfield& surface_;
  std::size_t store_row_;
  std::vector<Vec3> views_, lights_;
  BtfResampleOptions options_;
  std::uint16_t white_;
};

}  // namespace spax
