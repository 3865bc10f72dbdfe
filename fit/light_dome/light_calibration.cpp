#include "fit/light_dome/light_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"
#include "spectral/median.hpp"

namespace spax {
Highlight find_highlight(const GreyImage& image, const SphereInImage& sphere, const std::string& name, float clip_level) {
  if (image.width != sphere.width || image.height != sphere.height)
    throw InputError(name + ": the image is " + std::to_string(image.width) + "x" + std::to_string(image.height) + ", the sphere's mask " +
                     std::to_string(sphere.width) + "x" + std::to_string(sphere.height));
  const std::size_t w = image.width, h = image.height;
  // The sphere less a rim of 1.5 px, where its edge mixes with the background.
  std::vector<std::uint8_t> on(w * h, 0);
  std::vector<double> values;
  float peak = -INFINITY;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      if (sphere.inside(x, y, 1.5) && std::isfinite(image.at(x, y))) {
        on[y * w + x] = 1, values.push_back(image.at(x, y)), peak = std::max(peak, image.at(x, y));
      }
  if (values.size() < 20) throw InputError(name + ": the sphere covers fewer than 20 pixels of the image");
  const double floor = median(values, 0.0);
  for (double& v : values) v = std::abs(v - floor);
  const double sigma = 1.4826 * median(values, 0.0);
  if (!(peak - floor > 10 * sigma && peak > 2 * floor + 1e-6))
    throw InputError(name + ": no highlight on the sphere (brightest " + format_fixed(peak, 3) + " against a median of " + format_fixed(floor, 3) + ")");
  const double threshold = floor + 0.5 * (peak - floor);

  // 8-connected blobs above the threshold; keep the one with the most light above the median.
  std::vector<std::int32_t> blob(w * h, -1);
  std::vector<std::size_t> stack, best_pixels, pixels;
  double best_light = -1;
  std::size_t blobs = 0;
  for (std::size_t start = 0; start < w * h; ++start) {
    if (!on[start] || blob[start] >= 0 || image.values[start] < threshold) continue;
    pixels.clear(), stack.assign(1, start), blob[start] = static_cast<std::int32_t>(blobs);
    double light = 0;
    while (!stack.empty()) {
      const std::size_t p = stack.back();
      stack.pop_back(), pixels.push_back(p), light += image.values[p] - floor;
      const std::size_t px = p % w, py = p / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto qx = static_cast<std::ptrdiff_t>(px) + dx, qy = static_cast<std::ptrdiff_t>(py) + dy;
          if (qx < 0 || qy < 0 || qx >= static_cast<std::ptrdiff_t>(w) || qy >= static_cast<std::ptrdiff_t>(h)) continue;
          const std::size_t q = static_cast<std::size_t>(qy) * w + static_cast<std::size_t>(qx);
          if (on[q] && blob[q] < 0 && image.values[q] >= threshold) blob[q] = static_cast<std::int32_t>(blobs), stack.push_back(q);
        }
    }
    ++blobs;
    if (light > best_light) best_light = light, best_pixels = pixels;
  }
  if (best_pixels.size() > values.size() / 10)
    throw InputError(name + ": no compact highlight on the sphere: its brightest region covers " +
                     format_fixed(100.0 * static_cast<double>(best_pixels.size()) / static_cast<double>(values.size()), 0) +
                     " % of it (is it a mirror sphere, and is the mask on it?)");

  Highlight out;
  out.blobs = blobs, out.pixels = best_pixels.size();
  // The blob and 3 px around it (where the lens spreads a highlight's light), each pixel weighted
  // by its light above the local background, the median of the next 3 px out (the sphere's
  // reflection of the surroundings varies): the centre of the highlight's light in the image,
  // where the lens blurred it symmetrically; its mirror direction is the light's.
  std::vector<std::uint8_t> use(w * h, 0);  // 1: weighed, 2: the background ring
  const std::int32_t chosen = blob[best_pixels.front()];
  for (int ring = 1; ring <= 2; ++ring)
    for (std::size_t p : best_pixels) {
      const std::size_t px = p % w, py = p / w, reach = ring == 1 ? 3 : 6;
      for (std::size_t y = py > reach ? py - reach : 0; y <= std::min(h - 1, py + reach); ++y)
        for (std::size_t x = px > reach ? px - reach : 0; x <= std::min(w - 1, px + reach); ++x) {
          const std::size_t q = y * w + x;
          if (on[q] && !use[q] && (blob[q] < 0 || blob[q] == chosen)) use[q] = static_cast<std::uint8_t>(ring);
        }
    }
  std::vector<double> ring;
  for (std::size_t p = 0; p < w * h; ++p)
    if (use[p] == 2) ring.push_back(image.values[p]);
  const double background = median(ring, floor);
  double weight = 0, sx = 0, sy = 0;
  for (std::size_t p = 0; p < w * h; ++p) {
    if (use[p] != 1) continue;
    const double wt = std::max(image.values[p] - background, 0.0);
    if (image.values[p] >= clip_level) ++out.clipped;
    weight += wt, sx += wt * (static_cast<double>(p % w) + 0.5), sy += wt * (static_cast<double>(p / w) + 0.5);
  }
  if (!(weight > 0)) throw InputError(name + ": the highlight has no light above its surroundings");
  out.x_px = sx / weight, out.y_px = sy / weight;
  const std::optional<Eigen::Vector3d> d = sphere.mirror_direction_at(out.x_px, out.y_px);
  if (!d) throw InputError(name + ": the highlight's centre is off the sphere");
  out.direction = *d;
  return out;
}

WhiteTarget white_target(const GreyImage& mask, const SphereCamera& camera, const std::string& name) {
  WhiteTarget t;
  float top = 0;
  for (float v : mask.values) top = std::max(top, v);
  if (!(top > 0)) throw InputError(name + ": the white target's mask is empty");
  try {
    t.sphere = sphere_from_mask(mask, camera, name);
    t.is_sphere = true;
  } catch (const InputError&) {
    t.is_sphere = false;  // not a disc: a flat card
  }
  for (std::size_t y = 0; y < mask.height; ++y)
    for (std::size_t x = 0; x < mask.width; ++x)
      if (t.is_sphere ? t.sphere.inside(x, y, 2.0) : mask.at(x, y) >= 0.5f * top) t.pixels.push_back(y * mask.width + x);
  if (t.pixels.empty()) throw InputError(name + ": the white target's mask has no pixel inside");
  return t;
}

double white_intensity(const WhiteTarget& target, const GreyImage& channel, const Eigen::Vector3d& light, const std::string& name) {
  std::vector<double> ratios;
  for (std::size_t p : target.pixels) {
    const double v = channel.values[p];
    if (!std::isfinite(v)) continue;
    double c = light.z();
    if (target.is_sphere) {
      const auto n = target.sphere.normal_at(static_cast<double>(p % channel.width) + 0.5, static_cast<double>(p / channel.width) + 0.5);
      if (!n) continue;
      c = n->dot(light);
    }
    if (c > 0.2) ratios.push_back(v / c);
  }
  if (ratios.empty()) throw InputError(name + ": no pixel of the white target is lit (cos θi > 0.2) by this light");
  const double e = median(ratios, 0.0);
  if (!(e > 0)) throw InputError(name + ": the white target is black under this light");
  return e;
}

}  // namespace spax
