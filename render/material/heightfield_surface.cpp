#include "render/material/heightfield_surface.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

HeightfieldSurface::HeightfieldSurface(const Material& material) : material_(material) {
  const Heightfield& hf = material.heightfield;
  const Representation& rep = material.primary();
  if (rep.width() != hf.width() || rep.height() != hf.height())
    throw InputError("material '" + material.name + "': maps are " + std::to_string(rep.width()) + "x" + std::to_string(rep.height()) +
                     " but the heightfield is " + std::to_string(hf.width()) + "x" + std::to_string(hf.height()));
  if (!material.regions.empty() && material.regions.size() != hf.width() * hf.height())
    throw InputError("material '" + material.name + "': its region map has " + std::to_string(material.regions.size()) + " texels, not " +
                     std::to_string(hf.width() * hf.height()));
}

TriangleMesh::Box HeightfieldSurface::bounds() const {
  const Heightfield& hf = material_.heightfield;
  return {Vec3(0, 0, hf.min_height()), Vec3(hf.extent_x(), hf.extent_y(), hf.max_height())};
}

// The frame in which each texel of a footprint is evaluated. A texel's normal map is relative to
// the surface frame at its own sample (as the fit wrote it), so its shading normal is N = F(n_map)
// with F that frame; between texels the shading normal is the bilinear mix of the texels' N,
// normalised, as the geometric normal is of the samples' normals (Phong's interpolation); each
// texel is evaluated in its own frame turned by the rotation from its N to that mix. A normal map
// without detail gives the smooth geometric normal exactly, and a scan whose normal maps cancel a
// noisy heightfield's slopes shades smoothly between texels. Nearest: the frame at the hit.
std::optional<AppearanceHit> HeightfieldSurface::intersect(const Ray& ray, TextureFilter filter) const {
  const Heightfield& hf = material_.heightfield;
  const Representation& rep = material_.primary();
  const auto hit = hf.intersect(ray, 0.0, INFINITY);
  if (!hit) return std::nullopt;
  AppearanceHit h;
  h.position = hit->position;
  h.normal = h.offset_normal = hf.normal_at(hit->u, hit->v);
  h.footprint = texel_footprint(hit->u, hit->v, hf.width(), hf.height(), filter);
  const std::size_t x = std::min<std::size_t>(static_cast<std::size_t>(std::lround(hit->u)), hf.width() - 1);
  const std::size_t y = std::min<std::size_t>(static_cast<std::size_t>(std::lround(hit->v)), hf.height() - 1);
  h.texel = static_cast<std::int32_t>(y * hf.width() + x);
  if (filter == TextureFilter::Nearest) {
    h.frames[0] = LocalFrame::from_normal(h.normal);
    return h;
  }
  Vec3 shading[4], mix = Vec3::Zero();
  for (int f = 0; f < h.footprint.count; ++f) {
    const std::size_t tx = h.footprint.texel[f] % hf.width(), ty = h.footprint.texel[f] / hf.width();
    h.frames[f] = LocalFrame::from_normal(hf.sample_normal(tx, ty));
    shading[f] = h.frames[f].to_world(rep.shading_normal(tx, ty));
    mix += h.footprint.weight[f] * shading[f];
  }
  mix.normalize();
  for (int f = 0; f < h.footprint.count; ++f) h.frames[f] = rotate_between(shading[f], mix, h.frames[f]);
  return h;
}

}  // namespace spax
