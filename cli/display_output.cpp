#include "cli/display_output.hpp"

#include <cmath>

#include "spectral/chromatic_adaptation.hpp"
#include "spectral/color_spaces.hpp"

namespace spax::cli {

Eigen::Matrix3d display_white_balance(const RenderResult& render, bool adapt) {
  const Eigen::Vector3d d65 = xy_to_xyz({0.3127, 0.3290}), white = render.white / render.white.y();
  return (adapt ? adaptation_matrix(AdaptationMethod::Bradford, white, d65) : Eigen::Matrix3d::Identity()) / render.white.y();
}

std::vector<std::uint8_t> display_pixels(const RenderResult& render, const DisplayTransform& display, bool adapt) {
  const Eigen::Vector3d d65 = xy_to_xyz({0.3127, 0.3290});
  const Eigen::Matrix3d m = display_white_balance(render, adapt);
  // The background's grey (sRGB 32, linear 0.0144) behind the share of a pixel's rays that miss,
  // mixed in linear light as a camera's pixel mixes it.
  const double grey = std::pow((32.0 / 255.0 + 0.055) / 1.055, 2.4);
  std::vector<Eigen::Vector3f> xyz(render.xyz.size());
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const double miss = render.coverage.empty() ? 0.0 : 1.0 - render.coverage[i];
    xyz[i] = (m * render.xyz[i].cast<double>() + miss * grey * d65).cast<float>();
  }
  std::vector<std::uint8_t> rgb = display.to_display(xyz);
  for (std::size_t i = 0; i < render.texel.size(); ++i)
    if (render.texel[i] < 0) rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = 32;
  return rgb;
}

}  // namespace spax::cli
