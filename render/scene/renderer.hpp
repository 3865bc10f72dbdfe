// The relighting renderer: rays against a surface (the exact heightfield of a flat sample, or an
// object's mesh through Embree), shadows from it, direct light from each light, integrated to XYZ. Spectral mode is exact; RGB mode reproduces an RGB
// pipeline (naive or prefiltered) in the chosen RGB space.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "render/material/appearance_surface.hpp"
#include "render/material/material.hpp"
#include "render/material/object.hpp"
#include "render/material/texel_footprint.hpp"
#include "render/scene/scene.hpp"
#include "spectral/observer.hpp"
#include "spectral/rgb_space.hpp"

namespace spax {

enum class RenderMode {
  Spectral,            // per texel tristimulus triples of each basis × light SPD (exact fast path)
  SpectralBruteForce,  // every band of every pixel, then integrated (the reference for the fast path)
  Rgb,                 // what an RGB renderer computes (see RgbMethod)
};

// Naive: material RGB = linear RGB of each basis spectrum under D65 with white (1, 1, 1); light
// RGB = linear RGB of its XYZ at Y = 1; relit = their product. Prefiltered (Ward &
// Eydelberg-Vileshin 2002): material RGB is taken under the first light's SPD and divided by
// that light's RGB, which makes one bounce of that light exact.
enum class RgbMethod { Naive, Prefiltered };

struct RenderOptions {
  RenderMode mode = RenderMode::Spectral;
  const RgbSpace* rgb_space = nullptr;  // srgb when null
  RgbMethod rgb_method = RgbMethod::Naive;
  const Observer* observer = nullptr;   // CIE 1931 when null
  bool shadows = true;
  TextureFilter filter = TextureFilter::Bilinear;
  // Rays per pixel on a stratified grid (rows × columns = N, jittered by a hash of the pixel and
  // the sample, so the image is the same on every run and thread count); 1: the pixel's centre.
  unsigned samples_per_pixel = 1;
  unsigned threads = 0;  // 0: all cores
  // Called now and then with the fraction of rows done (from one worker thread at a time).
  std::function<void(double)> progress;
};

struct RenderResult {
  std::size_t width = 0, height = 0;
  // The mean over the pixel's rays, 0 for rays that miss. Y = 1 is a white diffuser facing a light
  // of intensity 1.
  std::vector<Eigen::Vector3f> xyz;
  std::vector<std::int32_t> texel;   // nearest texel of the pixel's first ray that hits, −1 for background
  std::vector<float> coverage;       // the fraction of the pixel's rays that hit the material
  // 1 where the texels the pixel's rays filter (or reach) lie in more than one of the material's
  // regions: its colour mixes regions' spectra. All 0 for a material without regions.
  std::vector<std::uint8_t> mixed;
  // XYZ of a flat, unshadowed perfect white diffuser under the same lights: the reference white.
  Eigen::Vector3d white;
};

RenderResult render(const AppearanceSurface& surface, const Camera& camera, const std::vector<Light>& lights, const RenderOptions& options = {});
// A flat sample (its heightfield) or a whole object (its mesh, through Embree).
RenderResult render(const Material& material, const Camera& camera, const std::vector<Light>& lights, const RenderOptions& options = {});
RenderResult render(const Object& object, const Camera& camera, const std::vector<Light>& lights, const RenderOptions& options = {});

// The fast path's per-texel triples: for each light SPD (normalised to Y = 1 over the material's
// grid) and texel, the XYZ of each basis spectrum under it; in RGB mode the RGB pipeline's
// product taken back to XYZ (prefiltered: by the first SPD). Index (spd · texels + t) · bases + j.
// A pixel's XYZ is Σ_j π E cos θi c_j(ωi, ωo) triple_j.
std::vector<Eigen::Vector3f> texel_triples(const Representation& rep, const std::vector<SampledSpectrum>& spds, const RenderOptions& options = {});
// The same for a representation whose basis spectra every texel shares (a BTF's): texel (0, 0)'s
// triples only. Index spd · bases + j.
std::vector<Eigen::Vector3f> shared_basis_triples(const Representation& rep, const std::vector<SampledSpectrum>& spds, const RenderOptions& options = {});
// XYZ of a white diffuser's triple under the SPD (Y = 1): the scene white's colour.
Eigen::Vector3d light_white(const SampledSpectrum& spd, const WavelengthGrid& grid, const Observer& observer);

}  // namespace spax
