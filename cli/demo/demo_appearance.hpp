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
#include "render/scene/renderer.hpp"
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

// L*a*b* (D65) of what a display shows of a render: the scene white adapted to D65 (Bradford) at
// Y = 1, linear sRGB clipped to [0, 1] as the display clips it. NaN for the background.
std::vector<Eigen::Vector3d> display_lab(const RenderResult& render);
// CIEDE2000 between two such images over the pixels both show (and `only` allows), written into
// `map` and `valid` when given.
AppearanceStats compare_lab(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, std::vector<float>* map, std::vector<bool>* valid,
                            const std::vector<bool>* only = nullptr);

// Renders DIR/appearance_{truth,truth_resampled,scan}_<illuminant>.png and the ΔE00 maps
// DIR/appearance_de00_<illuminant>.png (scan against the resampled truth) under D65 and A
// (bilinear texels, 4 rays per pixel: what report.json and the page say).
std::vector<AppearanceComparison> compare_appearance(const std::filesystem::path& dir, const Material& scan, const HeightRaster& raster, const Material& truth);
// "appearance": {"resampling": .., "D65": {"de00_mean": .., "de00_p95": .., "de00_over_5_fraction": .., "full_resolution": {..}}, ..}
void appearance_json(Json& j, const std::vector<AppearanceComparison>& comparisons);
// The page's section: the three renders and the map per illuminant, the figures, how the truth was resampled.
std::string appearance_html(const std::vector<AppearanceComparison>& comparisons, double pitch_mm, double truth_pitch_mm);

}  // namespace spax::cli
