// Ray casting on a whole object through Embree: builtin:vase (330 000 triangles at the default
// 512 segments), nearest-hit and occlusion rays per second on one thread, and a 1024² render of
// the vase with shadows on all threads against the same render of the tile's heightfield.
#include <cstdio>
#include <random>
#include <string>

#include "bench/bench.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/scene/renderer.hpp"
#include "render/surface/mesh_ray_caster.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int rays(int argc, char** argv) {
  const std::size_t size = argc > 1 ? std::stoul(argv[1]) : 1024;
  const Object vase = builtin_object("vase");
  const TriangleMesh& mesh = *vase.mesh;
  Stopwatch build;
  const MeshRayCaster caster(mesh);
  const double build_s = build.seconds();

  // Rays from around the object toward points inside its bounds; then from the points they hit
  // toward random directions of the hemisphere over each hit (shadow rays).
  const TriangleMesh::Box box = mesh.bounds();
  const Vec3 centre = 0.5 * (box.low + box.high);
  const double radius = (box.high - box.low).norm();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t n = 1 << 20;
  std::vector<Ray> primary(n);
  for (Ray& r : primary) {
    const Vec3 from = centre + radius * spherical_direction(std::acos(2 * u(rng) - 1), 2 * M_PI * u(rng));
    const Vec3 to = box.low + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.high - box.low);
    r = {from, (to - from).normalized()};
  }
  Stopwatch watch;
  std::vector<MeshHit> hits;
  hits.reserve(n);
  for (const Ray& r : primary)
    if (auto h = caster.intersect(r, 0, INFINITY)) hits.push_back(*h);
  const double primary_s = watch.seconds();
  std::vector<Ray> shadow;
  for (const MeshHit& h : hits) {
    const Vec3 n_ = h.geometric_normal.dot(primary[shadow.size() % n].direction) > 0 ? Vec3(-h.geometric_normal) : h.geometric_normal;
    const LocalFrame f = LocalFrame::from_normal(n_);
    shadow.push_back({h.position + 1e-3 * n_, f.to_world(sample_cosine_hemisphere(u(rng), u(rng)))});
  }
  Stopwatch watch2;
  std::size_t blocked = 0;
  for (const Ray& r : shadow) blocked += caster.occluded(r, 1e-4, INFINITY);
  const double shadow_s = watch2.seconds();

  // Whole renders on every thread: the vase (mesh) and the tile (heightfield), same image size.
  Camera camera;
  camera.width = camera.height = size;
  camera.theta = 65 * M_PI / 180, camera.phi = -M_PI / 2;
  Light light;
  light.direction = spherical_direction(50 * M_PI / 180, -M_PI / 3);
  light.spd = illuminant_by_name("D65");
  RenderOptions options;
  render(vase, camera, {light}, options);  // warm-up
  Stopwatch render_watch;
  const RenderResult vase_image = render(vase, camera, {light}, options);
  const double vase_s = render_watch.seconds();
  std::size_t covered = 0;
  for (float c : vase_image.coverage) covered += c > 0;
  const Material tile = builtin_material("tile", {512, 1, nullptr});
  Camera tile_camera = camera;
  tile_camera.theta = 0.35, tile_camera.phi = 0;
  Light tile_light = light;
  tile_light.direction = spherical_direction(0.7, 0.4);
  render(tile, tile_camera, {tile_light}, options);
  Stopwatch tile_watch;
  render(tile, tile_camera, {tile_light}, options);
  const double tile_s = tile_watch.seconds();

  const double primary_rate = static_cast<double>(n) / primary_s / 1e6, shadow_rate = static_cast<double>(shadow.size()) / shadow_s / 1e6;
  std::printf("rays: builtin:vase, %zu triangles, Embree BVH built in %.3f s\n", mesh.faces.size(), build_s);
  std::printf("  nearest hits, one thread : %.2f Mrays/s (%zu of %zu rays hit)\n", primary_rate, hits.size(), n);
  std::printf("  occlusion, one thread    : %.2f Mrays/s (%.0f%% blocked; Embree alone: about 3 M/s on 200 k triangles here)\n", shadow_rate,
              100.0 * static_cast<double>(blocked) / static_cast<double>(shadow.size()));
  std::printf("  render %zu² of the vase with shadows, %u threads: %.3f s (%zu pixels on the object); the tile's heightfield (512², the baseline): %.3f s\n",
              size, default_thread_count(), vase_s, covered, tile_s);
  std::printf("{\"bench\":\"rays\",\"triangles\":%zu,\"build_s\":%.4f,\"nearest_mrays_per_s_per_thread\":%.3f,\"occlusion_mrays_per_s_per_thread\":%.3f,"
              "\"vase_render_s\":%.4f,\"tile_render_s\":%.4f,\"pixels\":%zu,\"threads\":%u}\n",
              mesh.faces.size(), build_s, primary_rate, shadow_rate, vase_s, tile_s, size * size, default_thread_count());
  return 0;
}

}  // namespace spax::bench
