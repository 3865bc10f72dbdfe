#include "render/surface/mesh_ray_caster.hpp"

#include <cmath>
#include <string>

#include <embree3/rtcore.h>

#include "spectral/error.hpp"

namespace spax {

// One Embree device per caster: devices are cheap next to the BVH, and this keeps casters
// independent of each other's lifetimes.
struct MeshRayCaster::Scene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

MeshRayCaster::MeshRayCaster(const TriangleMesh& mesh) : mesh_(mesh), scene_(std::make_unique<Scene>()) {
  scene_->device = rtcNewDevice(nullptr);
  if (!scene_->device) throw std::runtime_error("Embree: cannot create a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  scene_->scene = rtcNewScene(scene_->device);
  rtcSetSceneBuildQuality(scene_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(scene_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree reads 16 bytes past the last vertex: the buffer gets one float of padding.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                                mesh.positions.size() + 1));
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    for (int k = 0; k < 3; ++k) vertices[3 * v + k] = mesh.positions[v][k];
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.faces.size()));
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) indices[3 * f + k] = mesh.faces[f][k];
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_->scene);
  if (rtcGetDeviceError(scene_->device) != RTC_ERROR_NONE) throw std::runtime_error("Embree: building the scene failed");
}

MeshRayCaster::~MeshRayCaster() = default;

namespace {

void fill_ray(RTCRay& r, const Ray& ray, double t_min, double t_max) {
  r.org_x = static_cast<float>(ray.origin.x()), r.org_y = static_cast<float>(ray.origin.y()), r.org_z = static_cast<float>(ray.origin.z());
  r.dir_x = static_cast<float>(ray.direction.x()), r.dir_y = static_cast<float>(ray.direction.y()), r.dir_z = static_cast<float>(ray.direction.z());
  r.tnear = static_cast<float>(t_min);
  r.tfar = std::isfinite(t_max) ? static_cast<float>(t_max) : INFINITY;
  // Debian's Embree is built with ray masks: a ray with mask 0 hits nothing.
  r.mask = 0xFFFFFFFFu;
  r.time = 0;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

std::optional<MeshHit> MeshRayCaster::intersect(const Ray& ray, double t_min, double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fill_ray(rh.ray, ray, t_min, t_max);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  MeshHit hit;
  hit.t = rh.ray.tfar;
  hit.face = rh.hit.primID;
  hit.b1 = rh.hit.u, hit.b2 = rh.hit.v;
  // The position from the barycentrics, not origin + t·d: exact on the triangle whatever the
  // ray's length (float t loses digits far from the object).
  const auto& f = mesh_.faces[hit.face];
  const Vec3 a = mesh_.positions[f[0]].cast<double>(), b = mesh_.positions[f[1]].cast<double>(), c = mesh_.positions[f[2]].cast<double>();
  hit.position = (1 - hit.b1 - hit.b2) * a + hit.b1 * b + hit.b2 * c;
  hit.geometric_normal = (b - a).cross(c - a).normalized();
  return hit;
}

bool MeshRayCaster::occluded(const Ray& ray, double t_min, double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  fill_ray(r, ray, t_min, t_max);
  rtcOccluded1(scene_->scene, &context, &r);
  return r.tfar < 0;  // Embree sets tfar to −∞ when something blocks the ray
}

namespace {

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct ClosestSearch {
  const TriangleMesh* mesh;
  Vec3 p;
  MeshRayCaster::Closest best{Vec3::Zero(), 0, INFINITY};
};

bool closest_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<ClosestSearch*>(args->userPtr);
  const auto& f = s->mesh->faces[args->primID];
  const Vec3 q = closest_on_triangle(s->p, s->mesh->positions[f[0]].cast<double>(), s->mesh->positions[f[1]].cast<double>(),
                                     s->mesh->positions[f[2]].cast<double>());
  const double d = (q - s->p).norm();
  if (d < s->best.distance) {
    s->best = {q, args->primID, d};
    args->query->radius = static_cast<float>(d);  // shrink the search to what could still be closer
    return true;
  }
  return false;
}

}  // namespace

std::optional<MeshRayCaster::Closest> MeshRayCaster::closest_point(const Vec3& p, double radius) const {
  RTCPointQuery query;
  query.x = static_cast<float>(p.x()), query.y = static_cast<float>(p.y()), query.z = static_cast<float>(p.z());
  query.time = 0, query.radius = static_cast<float>(radius);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  ClosestSearch search{&mesh_, p};
  rtcPointQuery(scene_->scene, &query, &context, closest_callback, &search);
  if (!(search.best.distance <= radius)) return std::nullopt;
  return search.best;
}

}  // namespace spax
