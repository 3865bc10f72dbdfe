// A scanned object against the object it was simulated from, texel by texel: each fitted atlas
// texel's surface point found on the true mesh (its closest point), and there the true region's
// appearance compared with the texel's: the shading normal, the lobe's roughness, the anisotropy
// axis (where the truth is anisotropic: the vase's brushed rim) and the diffuse colour.
#pragma once
#include <string>
#include <vector>

#include "fit/scan/scan_pipeline.hpp"
#include "render/material/material.hpp"
#include "render/material/object.hpp"

namespace spax {

struct ObjectRecovery {
  struct Part {
    std::string name;          // a region of the truth, or "all"
    std::size_t texels = 0;    // fitted texels whose point lies within `reach_mm` of it
    double normal_deg_median = 0;
    // |α_fit / α_true − 1| of both axes, where the truth has a lobe (mean ks > 0.05) and so does
    // the scan (fit_lobe not 0: a texel whose samples hold no highlight keeps no lobe, and its α
    // says nothing); the share of the truth's lobed texels the scan gave none.
    double alpha_rel_median = 0, lobe_missing_fraction = 0;
    double phi_deg_median = 0;    // the anisotropy axis, where the truth's αy / αx > 1.5 (0 where none)
    double kd_de00_median = 0, kd_de00_mean = 0;  // CIEDE2000 of kd under D65 (CIE 1931)
    std::size_t specular_texels = 0, anisotropic_texels = 0;
  };
  Part all;
  std::vector<Part> regions;
  double reach_mm = 0;
  std::size_t far_texels = 0;  // fitted texels farther than reach_mm from the truth (left out)
};

// The Ward fit's prediction of the samples held out of it (ScanResult::held_out: frames the fit
// never saw), over fitted texels, as a relative RMSE ‖prediction − measured‖ / ‖measured‖, beside
// the measurements' own noise on the same scale √(Σ variance) / ‖measured‖: a fit that predicts
// unseen light as well as the camera measures it has a ratio near 1.
struct HeldOutError {
  std::size_t samples = 0;
  double rel_rmse = 0, noise_rel_rmse = 0;
  double rel_median = 0;  // median |prediction − measured| / (measured + 0.01)
  double noise_rel_median = 0;  // median σ / (measured + 0.01)
};
HeldOutError held_out_error(const ScanResult& scan, const WardFitSettings& model);

// `scan`: a scanned object (Material::mesh, a Lambert + Ward representation and its fit_flag
// map); `truth`: a per-region Lambert + Ward object (builtin:vase, a mesh with region models).
// Texels within `reach_mm` of the true surface count (≤ 0: two texels). InputError otherwise.
ObjectRecovery compare_object(const Material& scan, const Object& truth, double reach_mm = 0);

}  // namespace spax
