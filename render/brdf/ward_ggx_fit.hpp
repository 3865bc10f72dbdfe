// Ward → GGX by a numerical fit, for exports to targets that only have GGX (Trowbridge-Reitz):
// glTF's KHR_materials_anisotropy, MaterialX, pbrt-v4. The two lobes differ in shape (GGX has
// long tails and Smith masking), so no rule of thumb maps one α to the other; the fit chooses
// the GGX (αx, αy) and an energy scale s that best reproduce the Ward lobe's cosine-weighted
// reflectance, and reports what is left.
#pragma once
#include <map>
#include <tuple>
#include <mutex>
#include <utility>

#include "render/brdf/local_frame.hpp"
#include "render/brdf/ward.hpp"

namespace spax {

// The anisotropic GGX microfacet lobe with height-correlated Smith masking (glTF's
// KHR_materials_anisotropy form), no Fresnel: D · V, with V = G / (4 cos θi cos θo).
double ggx_lobe(double alpha_x, double alpha_y, const Vec3& i, const Vec3& o);

struct GgxFit {
  double alpha_x = 0, alpha_y = 0;  // GGX roughness along the Ward lobe's own axes
  double scale = 1;                 // GGX lobe × scale ≈ Ward lobe: fold it into the specular colour
  double rel_rmse = 0;              // of the cosine-weighted lobe, over the views and lights sampled
  double identity_rel_rmse = 0;     // the same for GGX α = Ward α (scale fitted): what the rule of thumb leaves
};

// The fit for one Ward lobe (ρs = 1): views at θo 0…75°, lights over the lobe's half-vector
// slopes, weighted by solid angle; Nelder–Mead on (ln αx, ln αy), the scale in closed form, or
// held at 1 with unit_scale (for targets whose specular cannot exceed 1: a lobe with ks = 1).
GgxFit fit_ggx_to_ward(const WardLobe& ward, bool unit_scale = false);

// Fits for a material's many (αx, αy): exact fits on a grid 2 % apart in ln αx and ln αy,
// made as texels need them and interpolated bilinearly (the map from Ward to GGX is smooth, and
// a fitted map has few distinct lobes but many texels). Thread-safe.
class WardGgxTable {
 public:
  explicit WardGgxTable(WardVariant variant) : variant_(variant) {}
  GgxFit operator()(double alpha_x, double alpha_y, bool unit_scale = false);
  // How many of the grid's fits have been made.
  std::size_t fits() const;
  static double node_alpha(long index);

 private:
  GgxFit node(long x, long y, bool unit_scale);
  WardVariant variant_;
  mutable std::mutex mutex_;
  std::map<std::tuple<long, long, bool>, GgxFit> fits_;
};

}  // namespace spax
