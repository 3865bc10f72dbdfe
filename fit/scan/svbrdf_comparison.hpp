// A scanned SVBRDF (or BTF) against the material that was simulated: normal, roughness, anisotropy axis
// and diffuse colour per texel, heights, and the fit's predictions of samples held out of it
// against the true material's values for the same directions (noise-free).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "fit/scan/scan_pipeline.hpp"
#include "render/device/capture.hpp"
#include "render/material/material.hpp"

namespace spax {

struct SvbrdfRecovery {
  double normal_deg_median = 0;   // fitted shading normal vs the true one (heightfield ∘ normal map)
  double alpha_rel_median = 0;    // |α_fit / α_true − 1| of αx and αy, texels whose truth is specular
  double phi_deg_median = 0;      // anisotropy axis, texels with true αy / αx > 1.5
  double kd_dE00_mean = 0;        // CIEDE2000 of kd under D65 (CIE 1931)
  double height_rmse_mm = 0;
  double rerender_rel_rmse = 0;   // ‖fit − truth‖ / ‖truth‖ over the held-out samples
  double rerender_rel_median = 0; // median |fit − truth| / (truth + 0.01) over them
  double measured_rel_rmse = 0;   // ‖measured − truth‖ / ‖truth‖: how far the held-out samples themselves are from the truth
  // A BTF only: the same for the truth itself tabulated on the BTF's direction sampling and
  // interpolated as the BTF is (no measurement, no compression): what the sampling can hold.
  double sampling_floor_rel_rmse = 0;
  struct Region {
    std::string name;
    double rerender_rel_rmse = 0, sampling_floor_rel_rmse = 0;  // the floor: a BTF only
  };
  std::vector<Region> regions;  // the held-out relative RMSE per region of the truth
  std::size_t texels = 0, specular_texels = 0, anisotropic_texels = 0, held_out_samples = 0;
};

struct SvbrdfComparison {
  // Over texels where the true surface is smooth at the texel's scale (its normal turns by less
  // than `smooth_deg` across the texel): what one texel can hold. Grooves and ridges narrower
  // than a texel (or a camera pixel) are not, and `all` shows what they cost.
  SvbrdfRecovery smooth, all;
  double smooth_deg = 0;
};

// The scan's specular colour against the truth's, over every scanned texel that lies on the truth
// (its nearest truth texel): whether highlights have a colour or noise, lobes the truth does not
// have, each region's highlight colour, and fits that failed on the raster's border. A texel
// "has a lobe" where its mean ks over the grid exceeds 0.01.
struct SpecularColourRecovery {
  std::size_t lobe_texels = 0;             // scanned texels with a lobe
  double ks_cv_over_half_fraction = 0;     // of those, the share whose ks varies over the grid by a coefficient of variation > 0.5
  std::size_t lobe_free_truth_texels = 0;  // texels whose truth has no lobe (ks 0)
  double lobe_on_lobe_free_fraction = 0;   // of those, the share the scan gave a lobe
  std::size_t border_texels = 0;
  double border_filled_fraction = 0, inside_filled_fraction = 0;  // fit_flag 1 (own fit failed) on the outer rows and columns, and inside
  struct Region {
    std::string name;
    std::size_t texels = 0;
    bool truth_has_lobe = false;  // most of its truth texels have one
    double lobe_fraction = 0;     // the share of its scanned texels with a lobe
    double ks_cv_median = 0;      // over its scanned lobes
    // Where both have a lobe: CIEDE2000 of ks as a reflectance under D65 (CIE 1931), the scan's
    // scaled to the truth's luminance first: the highlight's colour, not its strength (which
    // trades against F0 under Fresnel).
    double ks_dE00_mean = 0;
  };
  std::vector<Region> regions;
};
SpecularColourRecovery compare_specular_colour(const ScanResult& scan, const Material& truth);

// Texels compared: fitted ones (flag 0) with height confidence ≥ 0.5, 2 texels inside the
// truth's border. The truth's texel is the nearest to the raster cell's position.
SvbrdfComparison compare_svbrdf(const ScanResult& scan, const Material& truth, const Capture& capture, double smooth_deg = 1.0);

}  // namespace spax
