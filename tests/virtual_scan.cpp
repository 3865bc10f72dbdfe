#include "virtual_scan.hpp"

#include "render/material/builtin_materials.hpp"
#include "render/device/virtual_scanner.hpp"

namespace spax::test {

VirtualScan virtual_scan(const Tac7Options& options, bool noise, std::size_t tile_resolution, WardVariant variant) {
  VirtualScan s{tac7_capture_plan(options), builtin_material("tile", {tile_resolution, 1, nullptr, variant}), {}};
  SimulationOptions so;
  so.noise = noise;
  s.frames = simulate_frames(s.truth, s.capture, so);
  return s;
}

}  // namespace spax::test
