// Virtual-scanner throughput: frames per second for builtin:tac7 at a stated camera resolution
// (default 64², the demo size) of builtin:tile, against the same frames without sensor noise.
#include <cstdio>
#include <string>

#include "bench/bench.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int simulate(int argc, char** argv) {
  Tac7Options o;
  o.resolution = argc > 1 ? static_cast<std::uint32_t>(std::stoul(argv[1])) : 64;
  o.turntable_steps = 2;
  const Material tile = builtin_material("tile", {256, 1, nullptr});
  const Capture plan = tac7_capture_plan(o);
  SimulationOptions noisy, clean;
  clean.noise = false;
  simulate_frames(tile, plan, clean);  // warm-up
  Stopwatch a;
  simulate_frames(tile, plan, noisy);
  const double t_noisy = a.seconds();
  Stopwatch b;
  simulate_frames(tile, plan, clean);
  const double t_clean = b.seconds();
  const double frames = static_cast<double>(plan.frames.size());
  std::printf("simulate: builtin:tac7, %u² pixels per frame, %zu frames (4 cameras × 2 steps), builtin:tile 256², %u threads\n",
              o.resolution, plan.frames.size(), default_thread_count());
  std::printf("  with sensor noise   : %.3f s  %8.1f frames/s  %6.2f Mpixel/s\n", t_noisy, frames / t_noisy,
              frames * o.resolution * o.resolution / t_noisy / 1e6);
  std::printf("  without noise       : %.3f s  %8.1f frames/s\n", t_clean, frames / t_clean);
  std::printf("{\"bench\":\"simulate\",\"resolution\":%u,\"frames\":%zu,\"threads\":%u,\"frames_per_s\":%.1f,\"frames_per_s_no_noise\":%.1f}\n",
              o.resolution, plan.frames.size(), default_thread_count(), frames / t_noisy, frames / t_clean);
  return 0;
}

}  // namespace spax::bench
