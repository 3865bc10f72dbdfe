// Single-view multi-light images (a light dome, a photometric-stereo or RTI set): one
// orthographic camera looking down −z, many calibrated directional lights. The images become a
// sample store on a flat raster, so the SVBRDF fit, the dichromatic backend and photometric
// stereo run on them unchanged.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/geometry/height_from_points.hpp"
#include "fit/samples/sample_store.hpp"

namespace spax {

struct LightImage {
  std::size_t width = 0, height = 0, channels = 0;  // channels 1 (grey) or 3 (R, G, B)
  std::vector<float> values;                        // linear, interleaved, row 0 at the top, divided by the light's intensity
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit, toward the light, camera frame (x right, y up, z toward the camera)
  float clip_level = 1.0f;                          // values at or above it are clipped (infinite for floating-point images)
};

// The store (one band per channel, named by `channel_names` as white light behind that filter;
// empty names for grey): per pixel
// inside `mask` (empty: all; row 0 at the top), one sample per image and channel (but for
// clipped values, at or above the image's clip_level, which say only that it was brighter) with
// wi = direction, wo = +z, value as given and σ = relative_noise · value + noise_floor.
// Texel (x, y) is image pixel (x, height − 1 − y) (image_pixel), so texel y points up like the
// camera's y.
// InputError for images of different sizes or channel counts, or a light below the horizon.
SampleStore single_view_store(const std::vector<LightImage>& images, const std::vector<std::uint8_t>& mask,
                              const std::vector<std::string>& channel_names, double relative_noise = 0.01, double noise_floor = 0.002);

// The median angle (radians) from each light to its nearest neighbour: how finely the lights
// sample directions.
double light_spacing(const std::vector<LightImage>& images);

// The narrowest Ward lobe such lights can measure: α = tan(spacing / 4), whose 1/e width in the
// half vector (2·atan α) spans the half vectors' spacing (half the lights'). A narrower lobe
// falls between the lights, seen by one at most, and any α below it with a larger ks fits them
// as well, predicting glare at every direction in between.
double resolvable_alpha(double spacing);

// The image pixel (row 0 at the top) of texel t (row 0 at the bottom), and the other way round.
inline std::size_t image_pixel(std::size_t t, std::size_t width, std::size_t height) { return (height - 1 - t / width) * width + t % width; }

// The flat raster the store sits on: heights 0, confidence 1, `pitch_mm` per pixel.
HeightRaster flat_raster(std::size_t width, std::size_t height, double pitch_mm);

}  // namespace spax
