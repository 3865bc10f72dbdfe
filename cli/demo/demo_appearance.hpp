// The demo judged by what a person sees: the scan and the truth rendered alike (same view,
// light, texture filter and anti-aliasing, framing the same place) and compared pixel by pixel
// in CIEDE2000 on display sRGB, against the truth resampled to the scan's texel pitch (so
// resolution is not counted as error) and against the truth at its own resolution.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fit/geometry/height_from_points.hpp"
#include "formats/base/json.hpp"
#include "render/scene/audit.hpp"
#include "render/material/material.hpp"

namespace spax::cli {

struct AppearanceStats {
  DeltaEStats delta_e;
  double over_5_fraction = 0;  // of compared pixels with ΔE00 > 5
};

struct AppearanceComparison {
  std::string illuminant;
  AppearanceStats resampled, full_resolution;
  // The resampled comparison over pixels at least 2 texels from a border between the truth's
  // regions (edges of materials, the relief's outlines): where the rest of the error is not.
  AppearanceStats inside_regions;
  double inside_regions_share = 0;  // of the compared pixels
  // A perfect scan at the same pitch, sampling the truth at its texels' centres (bilinear height,
  // nearest texel), compared the same way: what two ideal representations at the scan's pitch
  // already differ by, overall and inside regions.
  AppearanceStats floor, floor_inside_regions;
};

// Renders DIR/appearance_{truth,truth_resampled,scan}_<illuminant>.png and the ΔE00 maps
// DIR/appearance_de00_<illuminant>.png (scan against the resampled truth) under D65 and A
// (bilinear texels, 4 rays per pixel: what report.json and the page say).
std::vector<AppearanceComparison> compare_appearance(const std::filesystem::path& dir, const Material& scan, const HeightRaster& raster, const Material& truth);
// "appearance": {"resampling": .., "D65": {"de00_mean": .., "de00_p95": .., "de00_over_5_fraction": .., "full_resolution": {..}}, ..}
void appearance_json(Json& j, const std::vector<AppearanceComparison>& comparisons);
// The page's section: the three renders and the map per illuminant, the figures, how the truth was resampled.
std::string appearance_html(const std::vector<AppearanceComparison>& comparisons, double pitch_mm, double truth_pitch_mm);

}  // namespace spax::cli
