// The BTF backend of `spax scan`: the sample store resampled texel by texel onto a ring
// sampling (fit/btf/btf_resample.hpp), holes filled (fit/btf/btf_hole_fill.hpp), and the result
// compressed as DFMF (fit/btf/dfmf_compress.hpp) without ever holding the whole BTF: each pass of
// the streamed SVD resamples its block of texels again. The material's spectra come from the
// bands through the linear spectral reconstruction, one basis spectrum per band.
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "fit/btf/btf_hole_fill.hpp"
#include "fit/btf/btf_resample.hpp"
#include "fit/btf/dfmf_compress.hpp"
#include "fit/geometry/height_from_points.hpp"
#include "render/material/btf_representation.hpp"
#include "render/material/material.hpp"

namespace spax {

struct BtfScanOptions {
  BtfScanOptions() { dfmf.svd.power_iterations = 1; }  // a BTF's spectrum falls fast: one is within 1 % of exact (spax demo --model btf)
  std::vector<DirectionRing> sampling = dome1_rings();  // for views and lights
  DfmfOptions dfmf;
  bool hole_fill = true;
  BtfResampleOptions resample;
  HoleFillOptions fill;
  std::size_t training_texels = 128;  // for the hole-filling basis: the best-covered of twice as many
  std::size_t block_texels = 128;     // resampled at a time
};

struct BtfScanResult {
  DfmfCompression compression;
  double fill_training_error = 0;  // the NMF's own fit on its training texels (0 without filling)
  double mean_confidence = 0;      // of the resampled pairs, over seen texels
  double training_seconds = 0;     // the hole-filling basis: its texels resampled, the NMF
  double resample_seconds = 0;     // resampling and filling, summed over the SVD's passes
  std::size_t texel_directions = 0;  // texels × direction pairs resampled per pass
};

// `store`: the whole raster's samples; `surface`: the raster as a heightfield.
BtfScanResult scan_btf(const SampleStore& store, const Heightfield& surface, const BtfScanOptions& options,
                       const std::function<void(double)>& progress = {});

// The BTF as a Material on the raster's heightfield. `sensitivities`: one row per band on `grid`.
// `seen`, when given: per texel whether it had samples; the others take the factors of the
// nearest texel that did (breadth-first over the raster).
Material btf_material(DfmfBtf btf, const HeightRaster& raster, const Eigen::MatrixXd& sensitivities, const WavelengthGrid& grid,
                      const std::vector<std::uint8_t>* seen = nullptr);

// The store with `fraction` of each texel's samples removed at random (deterministic per seed):
// holes like those occlusion leaves, for testing hole filling.
SampleStore thin_samples(const SampleStore& store, double fraction, std::uint64_t seed = 1);

}  // namespace spax
