// RGL-EPFL's measured isotropic BRDFs (Dupuy & Jakob 2018, "An Adaptive Parameterization for
// Efficient Material Acquisition and Rendering"): Mitsuba tensor files (version 1.0) holding the
// NDF, the projected area σ, the visible-NDF warp and the slices over the warped domain, RGB
// (`*_rgb.bsdf`, field rgb) or spectral (`*_spec.bsdf`, fields spectra and wavelengths),
// evaluated as the authors' readers powitacq_rgb and powitacq do; sampled onto points for
// fit-brdf. Anisotropic files are refused.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formats/measured/brdf_measurement.hpp"

namespace spax {

class RglBrdf {
public:
  // InputError naming the file and the field or offset for anything malformed.
  explicit RglBrdf(const std::filesystem::path& path);
  ~RglBrdf();
  RglBrdf(RglBrdf&&) noexcept;
  // f_r (1/sr) per channel for light direction `light` and view direction `view` (z = normal):
  // linear sRGB (negative values, out of gamut, clipped as the authors do) or per wavelength.
  Eigen::VectorXd brdf(const Eigen::Vector3d& light, const Eigen::Vector3d& view) const;
  const std::string& description() const;
  const std::vector<std::string>& channels() const;  // R, G, B or "<λ>nm"
  const std::vector<double>& wavelengths() const;    // empty for RGB

private:
  struct Data;
  std::unique_ptr<Data> data_;
};

bool looks_like_rgl(const std::filesystem::path& path);  // starts with "tensor_file\0"

// The BRDF on a grid of points: lights at θ = 0°, 5°, ..., 80° (φ = 0: the BRDF is isotropic),
// views at θ = 0°, 5°, ..., 85° and φ every 10°.
BrdfMeasurement rgl_measurement(const RglBrdf& brdf, const std::string& source);

}  // namespace spax
