// Relighting throughput at 1024² for builtin:tile: spectral fast path, RGB mode (the baseline)
// and brute-force band integration, in the same run; the spectral/RGB ratio is the figure. Also
// the texture filter against the nearest texel, and the cost per ray of 4 rays per pixel.
#include <cstdio>
#include <string>

#include "bench/bench.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/scene/renderer.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int relight(int argc, char** argv) {
  const std::size_t size = argc > 1 ? std::stoul(argv[1]) : 1024;
  Stopwatch build;
  const Material tile = builtin_material("tile", {size, 1, nullptr});
  const double build_s = build.seconds();
  Camera camera;
  camera.width = camera.height = size;
  camera.theta = 0.35;
  Light light;
  light.direction = spherical_direction(0.7, 0.4);
  light.spd = illuminant_by_name("F4");

  auto timed = [&](RenderMode mode, TextureFilter filter = TextureFilter::Bilinear, unsigned spp = 1) {
    RenderOptions options;
    options.mode = mode, options.filter = filter, options.samples_per_pixel = spp;
    render(tile, camera, {light}, options);  // warm-up
    double best = 1e30;
    RenderResult result;
    for (int k = 0; k < 3; ++k) {
      Stopwatch watch;
      result = render(tile, camera, {light}, options);
      best = std::min(best, watch.seconds());
    }
    return std::make_pair(best, result);
  };
  const auto [t_spectral, spectral] = timed(RenderMode::Spectral);
  const auto [t_rgb, rgb] = timed(RenderMode::Rgb);
  const auto [t_brute, brute] = timed(RenderMode::SpectralBruteForce);
  // The texture filter's cost (nearest: one lobe evaluation per light; bilinear: up to four) and
  // anti-aliasing's (per ray, which should stay the one-ray cost).
  const double t_nearest = timed(RenderMode::Spectral, TextureFilter::Nearest).first;
  const double t_spp4 = timed(RenderMode::Spectral, TextureFilter::Bilinear, 4).first;
  double worst = 0;
  for (std::size_t p = 0; p < spectral.xyz.size(); ++p) {
    const double scale = brute.xyz[p].cast<double>().norm();
    if (scale > 1e-6) worst = std::max(worst, (spectral.xyz[p] - brute.xyz[p]).cast<double>().norm() / scale);
  }
  const double mpix = static_cast<double>(size * size) / 1e6;
  std::printf("relight: builtin:tile %zu² texels (%zu bands), %zu² pixels, one directional F4 light, %u threads\n", size,
              tile.primary().grid().count, size, default_thread_count());
  std::printf("  material build   : %.3f s\n", build_s);
  std::printf("  spectral (fast)  : %.3f s  %6.2f Mpixel/s\n", t_spectral, mpix / t_spectral);
  std::printf("  rgb (baseline)   : %.3f s  %6.2f Mpixel/s\n", t_rgb, mpix / t_rgb);
  std::printf("  spectral (brute) : %.3f s  %6.2f Mpixel/s\n", t_brute, mpix / t_brute);
  std::printf("  spectral / rgb speed: %.2f (goal ≥ 0.8); fast vs brute max relative difference %.2e\n", t_rgb / t_spectral, worst);
  std::printf("  spectral, nearest texel (the baseline filter): %.3f s; bilinear costs %.2f× it\n", t_nearest, t_spectral / t_nearest);
  std::printf("  spectral, bilinear, 4 rays per pixel: %.3f s, %.3f s per ray-per-pixel (%.2f× one ray's)\n", t_spp4, t_spp4 / 4, t_spp4 / 4 / t_spectral);
  std::printf("{\"bench\":\"relight\",\"pixels\":%zu,\"texels\":%zu,\"bands\":%zu,\"threads\":%u,\"spectral_mpixel_per_s\":%.3f,"
              "\"rgb_mpixel_per_s\":%.3f,\"brute_force_mpixel_per_s\":%.3f,\"spectral_over_rgb\":%.3f,\"fast_vs_brute_max_rel\":%.3g,"
              "\"bilinear_over_nearest\":%.3f,\"spp4_per_ray_over_spp1\":%.3f}\n",
              size * size, size * size, tile.primary().grid().count, default_thread_count(), mpix / t_spectral, mpix / t_rgb,
              mpix / t_brute, t_rgb / t_spectral, worst, t_spectral / t_nearest, t_spp4 / 4 / t_spectral);
  return 0;
}

}  // namespace spax::bench
