// spax-bench atlas MESH [--pitch MM,...] [--cone DEG]: the texture atlas of a mesh file at some
// texel pitches — charts, size, utilisation, Sander's L2 and L∞ stretch, seconds. Vertices at the
// same position are welded first, so a mesh already cut along seams (spax geometry's -o) is
// charted afresh. The reference for stretch is Blender's ABF++ unwrap, run outside (not linked).
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "fit/atlas/texture_atlas.hpp"
#include "formats/geometry/mesh_file.hpp"

namespace spax::bench {
namespace {

TriangleMesh welded(const TriangleMesh& in) {
  TriangleMesh out;
  std::map<std::array<float, 3>, std::uint32_t> index;
  std::vector<std::uint32_t> remap(in.positions.size());
  for (std::size_t v = 0; v < in.positions.size(); ++v) {
    const std::array<float, 3> key = {in.positions[v].x(), in.positions[v].y(), in.positions[v].z()};
    auto [it, added] = index.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (added) {
      out.positions.push_back(in.positions[v]);
      if (!in.normals.empty()) out.normals.push_back(in.normals[v]);
    }
    remap[v] = it->second;
  }
  for (const auto& f : in.faces) out.faces.push_back({remap[f[0]], remap[f[1]], remap[f[2]]});
  return out;
}

}  // namespace

int atlas(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: spax-bench atlas MESH.ply [--pitch MM,MM,...] [--cone DEG]\n";
    return 2;
  }
  std::vector<double> pitches = {1.1, 0.55, 0.3};
  AtlasOptions options;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--pitch") == 0) {
      pitches.clear();
      std::stringstream list(argv[i + 1]);
      for (std::string item; std::getline(list, item, ',');) pitches.push_back(std::stod(item));
    } else if (std::strcmp(argv[i], "--cone") == 0) {
      options.charts.max_angle_deg = std::stod(argv[i + 1]);
    }
  }
  MeshReadOptions as_written;
  as_written.keep_placement = true;
  const TriangleMesh mesh = welded(read_mesh(argv[1], as_written).mesh);
  std::printf("%s: %zu vertices, %zu faces, %.0f mm², chart cone %.0f°\n", argv[1], mesh.positions.size(), mesh.faces.size(), mesh.surface_area(),
              options.charts.max_angle_deg);
  std::string json = "{\"bench\":\"atlas\",\"faces\":" + std::to_string(mesh.faces.size()) + ",\"atlases\":[";
  for (std::size_t k = 0; k < pitches.size(); ++k) {
    options.pitch_mm = pitches[k];
    const Stopwatch clock;
    const TextureAtlas a = build_atlas(mesh, options);
    const double s = clock.seconds();
    std::printf("pitch %.3g mm: %u charts, %u x %u texels, %.1f %% used, L2 stretch %.3f, max %.2f, %.2f s\n", pitches[k], a.charts, a.width, a.height,
                100 * a.utilisation, a.l2_stretch, a.max_stretch, s);
    char entry[256];
    std::snprintf(entry, sizeof entry, "%s{\"pitch_mm\":%g,\"charts\":%u,\"width\":%u,\"height\":%u,\"utilisation\":%.4f,\"l2_stretch\":%.4f,\"seconds\":%.3f}",
                  k ? "," : "", pitches[k], a.charts, a.width, a.height, a.utilisation, a.l2_stretch, s);
    json += entry;
  }
  std::printf("%s]}\n", json.c_str());
  return 0;
}

}  // namespace spax::bench
