#include "cli/demo/demo_appearance.hpp"

#include <algorithm>
#include <cmath>

#include "cli/display_output.hpp"
#include "formats/images/image_output.hpp"
#include "render/scene/false_colour.hpp"
#include "render/material/svbrdf_resample.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/rgb_space.hpp"

namespace spax::cli {
namespace {

constexpr double kViewTheta = 20, kLightTheta = 35, kLightPhi = 60;  // degrees, as the demo's other renders
constexpr std::size_t kSize = 384;
constexpr unsigned kSamplesPerPixel = 4;  // texels filtered bilinearly (the default)

// Pixels whose texel (in `r`, a render of `m`) has every texel within 2 in its own region.
std::vector<bool> inside_regions(const RenderResult& r, const Material& m) {
  const std::size_t w = m.heightfield.width(), h = m.heightfield.height();
  std::vector<bool> inside(r.texel.size(), false);
  for (std::size_t p = 0; p < r.texel.size(); ++p) {
    if (r.texel[p] < 0 || m.regions.empty()) continue;
    const std::size_t t = static_cast<std::size_t>(r.texel[p]), x = t % w, y = t / w;
    bool same = true;
    for (std::size_t j = y >= 2 ? y - 2 : 0; j <= std::min(y + 2, h - 1) && same; ++j)
      for (std::size_t i = x >= 2 ? x - 2 : 0; i <= std::min(x + 2, w - 1) && same; ++i) same = m.regions[j * w + i] == m.regions[t];
    inside[p] = same;
  }
  return inside;
}

void stats_json(Json& j, const AppearanceStats& s) {
  j.key("de00_mean").value(s.delta_e.mean).key("de00_median").value(s.delta_e.median).key("de00_p95").value(s.delta_e.p95);
  j.key("de00_over_5_fraction").value(s.over_5_fraction).key("pixels").value(static_cast<double>(s.delta_e.pixels));
}

}  // namespace

std::vector<Eigen::Vector3d> display_lab(const RenderResult& r) {
  const RgbSpace& srgb = RgbSpace::by_name("srgb");
  const Eigen::Vector3d d65 = xy_to_xyz({0.3127, 0.3290});
  const Eigen::Matrix3d to_rgb = srgb.from_xyz * display_white_balance(r);
  std::vector<Eigen::Vector3d> lab(r.xyz.size(), Eigen::Vector3d::Constant(NAN));
  for (std::size_t p = 0; p < r.xyz.size(); ++p)
    if (r.texel[p] >= 0) lab[p] = xyz_to_lab(srgb.to_xyz * (to_rgb * r.xyz[p].cast<double>()).cwiseMax(0.0).cwiseMin(1.0), d65);
  return lab;
}

AppearanceStats compare_lab(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, std::vector<float>* map, std::vector<bool>* valid,
                            const std::vector<bool>* only) {
  std::vector<float> de;
  std::size_t over = 0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (std::isnan(a[p].x()) || std::isnan(b[p].x()) || (only && !(*only)[p])) continue;
    const float e = static_cast<float>(delta_e_2000(a[p], b[p]));
    de.push_back(e), over += e > 5;
    if (map) (*map)[p] = e, (*valid)[p] = true;
  }
  AppearanceStats s;
  s.over_5_fraction = de.empty() ? 0 : static_cast<double>(over) / static_cast<double>(de.size());
  s.delta_e = delta_e_stats(std::move(de));
  return s;
}

std::vector<AppearanceComparison> compare_appearance(const std::filesystem::path& dir, const Material& scan, const HeightRaster& raster, const Material& truth) {
  TexelRaster at_scan{raster.width, raster.height, raster.pitch_mm, raster.origin_x_mm, raster.origin_y_mm};
  const Material resampled = resample_svbrdf(truth, at_scan);
  at_scan.filter = TexelRaster::Filter::Point;
  const Material sampled = resample_svbrdf(truth, at_scan);
  // Frame the scan's area, heights of all three, in each material's own frame.
  const Heightfield& th = truth.heightfield;
  const double low_z = std::min({scan.heightfield.min_height(), th.min_height(), resampled.heightfield.min_height(), sampled.heightfield.min_height()});
  const double high_z = std::max({scan.heightfield.max_height(), th.max_height(), resampled.heightfield.max_height(), sampled.heightfield.max_height()});
  const Vec3 extent(static_cast<double>(raster.width - 1) * raster.pitch_mm, static_cast<double>(raster.height - 1) * raster.pitch_mm, 0);
  const Vec3 scan_low(0, 0, low_z), truth_low(raster.origin_x_mm + 0.5 * th.extent_x(), raster.origin_y_mm + 0.5 * th.extent_y(), low_z);
  Camera camera;
  camera.theta = kViewTheta * M_PI / 180, camera.width = camera.height = kSize;
  Camera scan_camera = camera, truth_camera = camera;
  scan_camera.frame = Camera::Box{scan_low, scan_low + extent + Vec3(0, 0, high_z - low_z)};
  truth_camera.frame = Camera::Box{truth_low, truth_low + extent + Vec3(0, 0, high_z - low_z)};
  RenderOptions options;
  options.samples_per_pixel = kSamplesPerPixel;
  const DisplayTransform display;

  std::vector<AppearanceComparison> out;
  for (const char* name : {"D65", "A"}) {
    Light light;
    light.direction = spherical_direction(kLightTheta * M_PI / 180, kLightPhi * M_PI / 180);
    light.spd = illuminant_by_name(name);
    const RenderResult r_scan = render(scan, scan_camera, {light}, options), r_resampled = render(resampled, scan_camera, {light}, options);
    const RenderResult r_truth = render(truth, truth_camera, {light}, options);
    for (const auto& [who, r] : {std::pair{"scan", &r_scan}, {"truth_resampled", &r_resampled}, {"truth", &r_truth}})
      write_png(dir / ("appearance_" + std::string(who) + "_" + name + ".png"), r->width, r->height, display_pixels(*r, display));
    const std::vector<Eigen::Vector3d> lab_scan = display_lab(r_scan);
    std::vector<float> map(lab_scan.size(), 0.f);
    std::vector<bool> valid(lab_scan.size(), false);
    AppearanceComparison c;
    c.illuminant = name;
    const std::vector<Eigen::Vector3d> lab_resampled = display_lab(r_resampled);
    c.resampled = compare_lab(lab_scan, lab_resampled, &map, &valid);
    const std::vector<bool> inside = inside_regions(r_resampled, resampled);
    c.inside_regions = compare_lab(lab_scan, lab_resampled, nullptr, nullptr, &inside);
    c.inside_regions_share = static_cast<double>(c.inside_regions.delta_e.pixels) / static_cast<double>(std::max<std::size_t>(c.resampled.delta_e.pixels, 1));
    const std::vector<Eigen::Vector3d> lab_sampled = display_lab(render(sampled, scan_camera, {light}, options));
    c.floor = compare_lab(lab_sampled, lab_resampled, nullptr, nullptr);
    c.floor_inside_regions = compare_lab(lab_sampled, lab_resampled, nullptr, nullptr, &inside);
    c.full_resolution = compare_lab(lab_scan, display_lab(r_truth), nullptr, nullptr);
    const FalseColourImage image = false_colour_map(kSize, kSize, map, valid, 10.0, 2.0, "dE00");
    write_png(dir / ("appearance_de00_" + std::string(name) + ".png"), image.width, image.height, image.rgb);
    out.push_back(std::move(c));
  }
  return out;
}

void appearance_json(Json& j, const std::vector<AppearanceComparison>& comparisons) {
  j.key("appearance").begin_object();
  j.key("resampling").value("the truth box-filtered onto the scan's texel raster (area average of heights, kd, ks, F0 and normals; ln alpha; doubled-angle phi)");
  j.key("view").value("orthographic from 20 deg, light from 35 deg at azimuth 60 deg, 384 x 384, 4 rays per pixel, bilinear texels");
  j.key("sampling_floor").value("the truth sampled at the scan's texel centres (bilinear height, nearest texel), a perfect scan at the scan's pitch, against the resampled truth");
  for (const AppearanceComparison& c : comparisons) {
    j.key(c.illuminant).begin_object();
    stats_json(j, c.resampled);
    j.key("full_resolution").begin_object();
    stats_json(j, c.full_resolution);
    j.end_object().key("inside_regions").begin_object();
    stats_json(j, c.inside_regions);
    j.key("share_of_pixels").value(c.inside_regions_share);
    j.end_object().key("sampling_floor").begin_object();
    stats_json(j, c.floor);
    j.key("inside_regions").begin_object();
    stats_json(j, c.floor_inside_regions);
    j.end_object().end_object().end_object();
  }
  j.end_object();
}

std::string appearance_html(const std::vector<AppearanceComparison>& comparisons, double pitch_mm, double truth_pitch_mm) {
  const auto percent = [](double f) { return format_fixed(100 * f, 1) + " %"; };
  const auto goal = [](bool met) { return std::string(met ? " class=\"ok\"" : " class=\"miss\""); };
  std::string html = "<h2>What a person sees</h2>\n<p>The scan and the truth rendered alike (orthographic from 20°, light from 35° at azimuth 60°, "
                     "4 rays per pixel, texels filtered bilinearly, framing the same area) and compared pixel by pixel in CIEDE2000 on display sRGB. "
                     "So that resolution is not counted as error, the truth (texels " + format_fixed(truth_pitch_mm, 3) + " mm apart) is first resampled to the scan's " +
                     format_fixed(pitch_mm, 3) + " mm texels by a box filter: each texel the area average of the truth under it (heights, kd, ks, F0 and normals "
                     "as they are, roughness in ln α, the anisotropy axis as a doubled angle). Goal: p95 &lt; 3 and a share above 5 &lt; 2 %. "
                     "The sampling floor is a perfect scan at the same pitch (the truth sampled at the scan's texel centres, as a scan samples) compared "
                     "the same way: on the borders between materials two ideal representations at this pitch already differ that much.</p>\n"
                     "<table><tr><th>illuminant</th><th>mean ΔE00</th><th>95th percentile</th><th>share &gt; 5</th><th>2 texels or more inside a region: mean, p95, share &gt; 5 (of the pixels)</th>"
                     "<th>sampling floor: all, inside regions (mean, p95, share &gt; 5)</th><th>against the full-resolution truth: mean, p95, share &gt; 5</th></tr>\n";
  for (const AppearanceComparison& c : comparisons)
    html += "<tr><td>" + c.illuminant + "</td><td>" + format_fixed(c.resampled.delta_e.mean, 2) + "</td><td" + goal(c.resampled.delta_e.p95 < 3) + ">" +
            format_fixed(c.resampled.delta_e.p95, 2) + "</td><td" + goal(c.resampled.over_5_fraction < 0.02) + ">" + percent(c.resampled.over_5_fraction) + "</td><td>" +
            format_fixed(c.inside_regions.delta_e.mean, 2) + ", " + format_fixed(c.inside_regions.delta_e.p95, 2) + ", " + percent(c.inside_regions.over_5_fraction) + " (" +
            percent(c.inside_regions_share) + ")</td><td>" + format_fixed(c.floor.delta_e.mean, 2) + ", " + format_fixed(c.floor.delta_e.p95, 2) + ", " +
            percent(c.floor.over_5_fraction) + "; " + format_fixed(c.floor_inside_regions.delta_e.mean, 2) + ", " + format_fixed(c.floor_inside_regions.delta_e.p95, 2) +
            ", " + percent(c.floor_inside_regions.over_5_fraction) + "</td><td>" +
            format_fixed(c.full_resolution.delta_e.mean, 2) + ", " + format_fixed(c.full_resolution.delta_e.p95, 2) + ", " + percent(c.full_resolution.over_5_fraction) +
            "</td></tr>\n";
  html += "</table>\n";
  for (const AppearanceComparison& c : comparisons) {
    const std::string& n = c.illuminant;
    const auto figure = [&](const std::string& file, const std::string& caption) {
      return "<figure style=\"margin:0\"><img src=\"" + file + "_" + n + ".png\" style=\"width:100%\"><figcaption>" + caption + "</figcaption></figure>";
    };
    html += "<h3>Under " + n + "</h3>\n<div style=\"display:grid;grid-template-columns:1fr 1fr;gap:.6em;align-items:start\">" +
            figure("appearance_truth", "the truth") + figure("appearance_truth_resampled", "the truth resampled to the scan's pitch") +
            figure("appearance_scan", "the scan") + figure("appearance_de00", "ΔE00, the scan against the resampled truth") + "</div>\n";
  }
  return html;
}

}  // namespace spax::cli
