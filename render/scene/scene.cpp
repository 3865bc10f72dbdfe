#include "render/scene/scene.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

CameraRays::CameraRays(const Camera& camera, const Heightfield& hf)
    : CameraRays(camera, TriangleMesh::Box{Vec3(0, 0, hf.min_height()), Vec3(hf.extent_x(), hf.extent_y(), hf.max_height())}) {}

CameraRays::CameraRays(const Camera& camera, const TriangleMesh::Box& bounds) : camera_(camera) {
  const Camera::Box box = camera.frame ? *camera.frame : Camera::Box{bounds.low, bounds.high};
  centre_ = 0.5 * (box.low + box.high);
  back_ = spherical_direction(camera.theta, camera.phi);
  // Image "up" is world +y seen from straight above or below, else world +z projected onto the
  // image plane.
  const Vec3 reference = std::sin(camera.theta) < 1e-3 ? Vec3::UnitY() : Vec3::UnitZ();
  up_ = (reference - reference.dot(back_) * back_).normalized();
  right_ = up_.cross(back_);
  // Frame the heightfield's bounding box, keeping square pixels.
  double max_r = 0, max_u = 0, max_depth = 0;
  for (double x : {box.low.x(), box.high.x()})
    for (double y : {box.low.y(), box.high.y()})
      for (double z : {box.low.z(), box.high.z()}) {
        const Vec3 d = Vec3(x, y, z) - centre_;
        max_r = std::max(max_r, std::abs(d.dot(right_)));
        max_u = std::max(max_u, std::abs(d.dot(up_)));
        max_depth = std::max(max_depth, std::abs(d.dot(back_)));
      }
  const double aspect = static_cast<double>(camera.width) / static_cast<double>(camera.height);
  half_width_ = std::max(max_r, max_u * aspect) * 1.02;
  half_height_ = half_width_ / aspect;
  distance_ = camera.distance_mm > 0 ? camera.distance_mm : 3.0 * std::max(half_width_, half_height_) + max_depth;
}

Ray CameraRays::ray_at(double x, double y) const {
  const double sx = (2.0 * x / static_cast<double>(camera_.width) - 1.0) * half_width_;
  const double sy = (1.0 - 2.0 * y / static_cast<double>(camera_.height)) * half_height_;
  if (camera_.kind == Camera::Kind::Orthographic)
    return {centre_ + sx * right_ + sy * up_ + distance_ * back_, -back_};
  // Pinhole at `distance_`, its field of view framing the same rectangle through the centre.
  const Vec3 eye = centre_ + distance_ * back_;
  const Vec3 target = centre_ + sx * right_ + sy * up_;
  return {eye, (target - eye).normalized()};
}

void validate_scene(const Camera& camera, const std::vector<Light>& lights, const AppearanceSurface& surface) {
  if (camera.width == 0 || camera.height == 0 || camera.width > 16384 || camera.height > 16384)
    throw InputError("image size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                     " must be between 1x1 and 16384x16384");
  const TriangleMesh::Box box = surface.bounds();
  const auto inside = [&](const Vec3& p) { return (p.array() > box.low.array()).all() && (p.array() < box.high.array()).all(); };
  const double highest_view = surface.closed() ? M_PI : M_PI / 2;
  if (!(camera.theta >= 0 && (surface.closed() ? camera.theta <= highest_view : camera.theta < highest_view)) || !std::isfinite(camera.phi))
    throw InputError("view inclination " + format_number(camera.theta * 180 / M_PI) + "° must be in [0°, " + (surface.closed() ? "180°]" : "90°)"));
  if (!(camera.distance_mm >= 0) || !std::isfinite(camera.distance_mm))
    throw InputError("camera distance " + format_number(camera.distance_mm) + " mm must be positive and finite");
  if (camera.kind == Camera::Kind::Pinhole && camera.distance_mm > 0) {
    const Vec3 eye = 0.5 * (box.low + box.high) + camera.distance_mm * spherical_direction(camera.theta, camera.phi);
    if (inside(eye)) throw InputError("a pinhole " + format_number(camera.distance_mm) + " mm from the centre is inside '" + surface.name() + "'");
  }
  if (lights.empty()) throw InputError("the scene has no light");
  for (const Light& l : lights) {
    if (!(l.intensity > 0) || !std::isfinite(l.intensity))
      throw InputError("light intensity " + format_number(l.intensity) + " must be positive and finite");
    if (l.kind == Light::Kind::Directional) {
      if (!l.direction.allFinite() || !(l.direction.norm() > 0))
        throw InputError("a directional light needs a finite, non-zero direction");
      if (!surface.closed() && !(l.direction.z() > 1e-9))
        throw InputError("directional light at inclination " +
                         format_number(std::acos(std::clamp(l.direction.normalized().z(), -1.0, 1.0)) * 180 / M_PI) +
                         "° is on or below the horizon (needs < 90°)");
    } else if (!l.position.allFinite()) {
      throw InputError("a point light needs a finite position");
    } else if (surface.closed() ? inside(l.position) : !(l.position.z() > box.high.z())) {
      throw InputError(surface.closed() ? "point light at (" + format_number(l.position.x()) + ", " + format_number(l.position.y()) + ", " +
                                              format_number(l.position.z()) + ") mm is inside the bounds of '" + surface.name() + "'"
                                        : "point light at height " + format_number(l.position.z()) +
                                              " mm is not above the heightfield (highest point " + format_number(box.high.z()) + " mm)");
    }
  }
}

}  // namespace spax
