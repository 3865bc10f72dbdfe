// spax-bench: `spax-bench list`, `spax-bench NAME [options]`.
#include <cstring>
#include <exception>
#include <iostream>

#include "bench/bench.hpp"

namespace {
struct Entry {
  const char* name;
  const char* what;
  int (*run)(int, char**);
};
const Entry kBenches[] = {
    {"colorimetry", "reflectance spectra → L*a*b*, 10^6 spectra at 10 nm, against a naive per-spectrum loop",
     spax::bench::colorimetry},
    {"format", ".spax write/read MB/s and size at 1024² × 41 bands, against OpenEXR ZIP/PIZ and HDF5 + gzip", spax::bench::format},
    {"simulate", "virtual-scanner frames per second, builtin:tac7 at 64² (or the given size) on builtin:tile", spax::bench::simulate},
    {"hdr", "linear HDR merge, 4096² mono 16-bit × 3 exposures, against a per-pixel reference and the measured bandwidth limit",
     spax::bench::hdr},
    {"geometry", "Gray-code decoding (Mpixel/s) and triangulation (points/s) of one 2048² view of builtin:tac7", spax::bench::geometry},
    {"fit", "per-texel Lambert + anisotropic Ward fit (96 mono observations) in texels/s, against one Ceres Problem per texel; the dichromatic backend",
     spax::bench::fit},
    {"btf", "BTF resampling onto Dome 1, hole filling and DFMF compression in texel·direction pairs/s per core (synthetic TAC7-like capture), against Bonn's published pipeline",
     spax::bench::btf},
    {"scan", "end-to-end spax scan at 128² and 256² cameras (or the given sizes): texels/s, peak RSS, each stage's share, against the frames kept in memory",
     spax::bench::scan},
    {"calibrate", "camera calibration from holder-marker corners (256², 8 steps): Ceres against OpenCV's calibrateCamera, same corners, same model",
     spax::bench::calibrate},
    {"rays", "Embree rays per second on builtin:vase and a 1024² render of it with shadows", spax::bench::rays},
    {"atlas", "texture atlas of a mesh file at 1.1, 0.55 and 0.3 mm texels: charts, utilisation, L2 stretch, seconds (Blender's ABF++ the outside reference)",
     spax::bench::atlas},
    {"relight", "spectral relighting of builtin:tile at 1024², against RGB mode and brute force", spax::bench::relight},
};
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "list") == 0) {
    for (const auto& b : kBenches) std::cout << b.name << "\t" << b.what << "\n";
    return argc < 2 ? 2 : 0;
  }
  for (const auto& b : kBenches) {
    if (std::strcmp(argv[1], b.name) == 0) {
      try {
        return b.run(argc - 1, argv + 1);
      } catch (const std::exception& e) {
        std::cerr << "spax-bench " << b.name << ": " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "spax-bench: unknown benchmark '" << argv[1] << "' (spax-bench list)\n";
  return 2;
}
