#include "fit/light_dome/single_view.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "spectral/error.hpp"
#include "spectral/median.hpp"

namespace spax {

SampleStore single_view_store(const std::vector<LightImage>& images, const std::vector<std::uint8_t>& mask,
                              const std::vector<std::string>& channel_names, double relative_noise, double noise_floor) {
  if (images.empty()) throw InputError("image set: no images");
  const LightImage& first = images.front();
  const std::size_t w = first.width, h = first.height, c = first.channels;
  if (c != 1 && c != 3) throw InputError("image set: images must be grey or RGB");
  for (std::size_t k = 0; k < images.size(); ++k) {
    const LightImage& im = images[k];
    if (im.width != w || im.height != h || im.channels != c)
      throw InputError("image set: image " + std::to_string(k + 1) + " is " + std::to_string(im.width) + "x" + std::to_string(im.height) + "x" +
                       std::to_string(im.channels) + ", the first is " + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(c));
    if (!(im.direction.z() > 0)) throw InputError("image set: light " + std::to_string(k + 1) + " is not above the surface (z ≤ 0)");
  }
  if (!mask.empty() && mask.size() != w * h) throw InputError("image set: the mask is not the images' size");
  SampleStore store;
  store.width = w, store.height = h;
  if (channel_names.size() != c) throw std::invalid_argument("single_view_store: one name per channel");
  for (const std::string& name : channel_names) store.bands.push_back({"white", name, 0});
  store.offsets.assign(w * h + 1, 0);
  const Eigen::Vector3f wo(0, 0, 1);
  for (std::size_t t = 0; t < w * h; ++t) {
    const std::size_t pixel = image_pixel(t, w, h);
    if (mask.empty() || mask[pixel]) {
      for (const LightImage& im : images)
        for (std::size_t b = 0; b < c; ++b) {
          const float v = im.values[pixel * c + b];
          if (!std::isfinite(v) || v >= im.clip_level) continue;  // a clipped value is only a lower bound
          const double sigma = relative_noise * std::max(static_cast<double>(v), 0.0) + noise_floor;
          store.samples.push_back({im.direction.normalized().cast<float>(), wo, v, static_cast<float>(1 / (sigma * sigma)), static_cast<std::uint16_t>(b)});
        }
    }
    store.offsets[t + 1] = store.samples.size();
  }
  return store;
}

double light_spacing(const std::vector<LightImage>& images) {
  std::vector<double> nearest;
  for (std::size_t i = 0; i < images.size(); ++i) {
    double best = M_PI;
    for (std::size_t j = 0; j < images.size(); ++j)
      if (j != i) best = std::min(best, std::acos(std::clamp(images[i].direction.normalized().dot(images[j].direction.normalized()), -1.0, 1.0)));
    nearest.push_back(best);
  }
  return median(nearest, M_PI);
}

double resolvable_alpha(double spacing) { return std::tan(std::clamp(spacing, 0.0, 0.9 * M_PI) / 4); }

HeightRaster flat_raster(std::size_t width, std::size_t height, double pitch_mm) {
  HeightRaster r;
  r.width = width, r.height = height, r.pitch_mm = pitch_mm;
  r.origin_x_mm = -0.5 * pitch_mm * static_cast<double>(width - 1), r.origin_y_mm = -0.5 * pitch_mm * static_cast<double>(height - 1);
  r.height_mm.assign(width * height, 0.0f);
  r.confidence.assign(width * height, 1.0f);
  return r;
}

}  // namespace spax
