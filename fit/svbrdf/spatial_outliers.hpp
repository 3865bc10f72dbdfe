// Texels whose fit disagrees with every neighbour: the single-texel speckles a per-texel fit
// leaves where one texel's samples mislead it. A texel is compared with its 8 neighbours in
// appearance features — ln kd and ln ks over the short, middle and long thirds of the grid, ln αx,
// ln αy, the anisotropy ln(αy/αx) as a doubled-angle vector along φ, logit F0 (the lobe's
// features weighted by how specular the pair is) — each within a tolerance of 6 robust σ of
// all neighbour pairs' differences (never below a visible floor). Agreeing with no neighbour
// makes an outlier; agreeing with some (an edge between materials, a line one texel wide) keeps
// the texel as measured, so this is no blur.
#pragma once
#include <cstdint>
#include <vector>

#include "render/material/svbrdf_ward.hpp"

namespace spax {

// tested: texels to judge; reference: texels that count as neighbours (fitted ones). A texel
// with fewer than 3 reference neighbours is not judged. Returns 1 for each outlier.
std::vector<std::uint8_t> spatial_outliers(const SvbrdfWard& maps, const std::vector<std::uint8_t>& tested, const std::vector<std::uint8_t>& reference);

}  // namespace spax
