// Representation: what is evaluated at a texel for (ωi, ωo) in band values. Every model spax
// fits or reads (SVBRDF, dichromatic, BTF) is linear in a few spectral basis functions per
// texel, f(λ) = Σ_j c_j(ωi, ωo) · b_j(λ); the renderer uses that for its exact fast path.
#pragma once
#include <cstddef>
#include <span>
#include <string>

#include "render/brdf/local_frame.hpp"
#include "spectral/wavelength_grid.hpp"

namespace spax {

class Representation {
public:
  virtual ~Representation() = default;

  virtual std::string type() const = 0;  // "svbrdf-ward", ...
  virtual const WavelengthGrid& grid() const = 0;
  virtual std::size_t width() const = 0;
  virtual std::size_t height() const = 0;

  // Number of spectral basis functions per texel, and basis j of texel (x, y) on grid().
  virtual std::size_t basis_count() const = 0;
  virtual std::span<const float> basis(std::size_t x, std::size_t y, std::size_t j) const = 0;

  // The weights c_j for ωi, ωo given in the frame of the heightfield surface at the texel
  // (z = geometric normal, x = the material's u axis projected). Weights are BRDF values (sr⁻¹).
  virtual void weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const = 0;
  // The texel's shading normal in that frame ((0, 0, 1): the surface's own), which the renderer
  // interpolates between texels as a direction.
  virtual Vec3 shading_normal(std::size_t, std::size_t) const { return Vec3::UnitZ(); }
  // The BRDF in band values: Σ_j c_j b_j. Brute force, for checks and for band-wise consumers.
  void eval(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> out) const;
};

}  // namespace spax
