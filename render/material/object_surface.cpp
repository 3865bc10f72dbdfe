#include "render/material/object_surface.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

namespace {
const Object& validated(const Object& object) {
  validate_object(object);
  return object;
}
}  // namespace

ObjectSurface::ObjectSurface(const Object& object) : object_(validated(object)), caster_(*object.mesh), bounds_(object.mesh->bounds()) {
  epsilon_ = 1e-5 * (bounds_.high - bounds_.low).norm();
  if (object.texels == Object::Texels::PerRegion) {
    for (std::size_t r = 0; r < object.appearance->width(); ++r) regions_.push_back(static_cast<std::uint16_t>(r));
  } else {
    regions_ = object.texel_regions;
  }
}

std::optional<AppearanceHit> ObjectSurface::intersect(const Ray& ray, TextureFilter filter) const {
  const auto hit = caster_.intersect(ray, 0.0, INFINITY);
  if (!hit) return std::nullopt;
  const TriangleMesh& mesh = *object_.mesh;
  const Representation& rep = *object_.appearance;
  const auto& face = mesh.faces[hit->face];
  AppearanceHit h;
  h.position = hit->position;
  h.offset_normal = hit->geometric_normal;
  h.normal = interpolate(mesh.normals, face, hit->b1, hit->b2).cast<double>().normalized();
  if (h.offset_normal.dot(ray.direction) > 0) h.offset_normal = -h.offset_normal, h.normal = -h.normal;  // the back of a face
  // A smooth normal may lean past the ray at a silhouette; the geometric one never does.
  if (h.normal.dot(ray.direction) >= 0) h.normal = h.offset_normal;
  const Vec3 reference = mesh.tangents.empty() ? Vec3(Vec3::UnitX()) : Vec3(interpolate(mesh.tangents, face, hit->b1, hit->b2).cast<double>());
  const LocalFrame frame = LocalFrame::from_normal(h.normal, reference);
  if (object_.texels == Object::Texels::PerRegion) {
    const std::size_t region = mesh.face_region.empty() ? 0 : mesh.face_region[hit->face];
    h.footprint.texel[0] = region, h.footprint.weight[0] = 1, h.footprint.count = 1;
    h.texel = static_cast<std::int32_t>(region);
  } else {
    const Eigen::Vector2f uv = interpolate(mesh.uvs, face, hit->b1, hit->b2);
    const double u = uv.x() * static_cast<double>(rep.width() - 1), v = uv.y() * static_cast<double>(rep.height() - 1);
    h.footprint = texel_footprint(u, v, rep.width(), rep.height(), filter);
    const std::size_t x = static_cast<std::size_t>(std::lround(std::clamp(u, 0.0, double(rep.width() - 1))));
    const std::size_t y = static_cast<std::size_t>(std::lround(std::clamp(v, 0.0, double(rep.height() - 1))));
    h.texel = static_cast<std::int32_t>(y * rep.width() + x);
  }
  // Each texel's shading normal (relative to the surface frame) turns the frame, mixed between
  // texels as on a heightfield (HeightfieldSurface::intersect).
  Vec3 shading[4], mix = Vec3::Zero();
  for (int f = 0; f < h.footprint.count; ++f) {
    const std::size_t t = h.footprint.texel[f];
    shading[f] = frame.to_world(rep.shading_normal(t % rep.width(), t / rep.width()));
    mix += h.footprint.weight[f] * shading[f];
  }
  mix.normalize();
  for (int f = 0; f < h.footprint.count; ++f) h.frames[f] = rotate_between(shading[f], mix, rotate_between(h.normal, shading[f], frame));
  return h;
}

}  // namespace spax
