// Directions in the local shading frame (z = normal, x = tangent, right-handed) and the
// change of basis to and from it; cosine-weighted hemisphere sampling.
#pragma once
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spax {

using Vec3 = Eigen::Vector3d;

struct LocalFrame {
  Vec3 tangent, bitangent, normal;

  // A frame with this normal whose tangent is `reference` projected onto the tangent plane
  // (or any perpendicular if reference is parallel to the normal).
  static LocalFrame from_normal(const Vec3& normal, const Vec3& reference = Vec3::UnitX());
  // The same frame turned by phi about the normal (anisotropy rotation).
  LocalFrame rotated(double phi) const;

  Vec3 to_local(const Vec3& w) const { return {w.dot(tangent), w.dot(bitangent), w.dot(normal)}; }
  Vec3 to_world(const Vec3& w) const { return w.x() * tangent + w.y() * bitangent + w.z() * normal; }
};

inline LocalFrame LocalFrame::from_normal(const Vec3& normal, const Vec3& reference) {
  const Vec3 n = normal.normalized();
  Vec3 t = reference - reference.dot(n) * n;
  if (t.squaredNorm() < 1e-12) t = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()) - n * (std::abs(n.x()) < 0.9 ? n.x() : n.y());
  t.normalize();
  return {t, n.cross(t), n};
}

inline LocalFrame LocalFrame::rotated(double phi) const {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * tangent + s * bitangent, -s * tangent + c * bitangent, normal};
}

// The rotation taking unit a to unit b by the shortest arc, applied to x (Rodrigues' formula with
// v = a × b, cos = a · b; undefined for a = −b, which shading normals of one surface never are).
inline Vec3 rotate_between(const Vec3& a, const Vec3& b, const Vec3& x) {
  const Vec3 v = a.cross(b);
  const double c = a.dot(b);
  return c * x + v.cross(x) + v * (v.dot(x) / (1 + c));
}

// The frame turned by that rotation.
inline LocalFrame rotate_between(const Vec3& a, const Vec3& b, const LocalFrame& f) {
  return {rotate_between(a, b, f.tangent), rotate_between(a, b, f.bitangent), rotate_between(a, b, f.normal)};
}

// Direction of spherical angles (theta from z, phi from x toward y).
inline Vec3 spherical_direction(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Cosine-weighted direction on the upper hemisphere from two uniform numbers; pdf cosθ/π.
inline Vec3 sample_cosine_hemisphere(double u1, double u2) {
  const double r = std::sqrt(u1), phi = 2.0 * M_PI * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1))};
}

}  // namespace spax
