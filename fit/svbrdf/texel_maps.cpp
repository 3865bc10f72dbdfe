#include "fit/svbrdf/texel_maps.hpp"

#include <cmath>
#include <deque>

#include "render/brdf/local_frame.hpp"

namespace spax {

std::vector<std::int64_t> nearest_source(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& has) {
  std::vector<std::int64_t> source(width * height, -1);
  std::deque<std::size_t> queue;
  for (std::size_t t = 0; t < has.size(); ++t)
    if (has[t]) source[t] = static_cast<std::int64_t>(t), queue.push_back(t);
  while (!queue.empty()) {
    const std::size_t t = queue.front();
    queue.pop_front();
    const std::size_t x = t % width, y = t / width;
    const std::size_t next[4] = {x > 0 ? t - 1 : t, x + 1 < width ? t + 1 : t, y > 0 ? t - width : t, y + 1 < height ? t + width : t};
    for (std::size_t n : next)
      if (source[n] < 0) source[n] = source[t], queue.push_back(n);
  }
  return source;
}

SurfaceShading surface_shading(const Heightfield& hf, std::size_t t, const Eigen::Vector3d& normal, const Eigen::Vector3d& tangent) {
  const LocalFrame surface = LocalFrame::from_normal(hf.normal_at(static_cast<double>(t % hf.width()), static_cast<double>(t / hf.width())));
  Vec3 n = surface.to_local(normal);
  if (!(n.z() > 0.05)) n = Vec3::UnitZ();  // a shading normal must face up; the fit's flag map says which texels were odd
  n.normalize();
  const LocalFrame shading = LocalFrame::from_normal(n);
  const Vec3 local_tangent = surface.to_local(tangent);
  return {n.cast<float>(), static_cast<float>(std::atan2(local_tangent.dot(shading.bitangent), local_tangent.dot(shading.tangent)))};
}

}  // namespace spax
