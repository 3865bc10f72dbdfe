#include "cli/demo_btf.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

#include "cli/number_arguments.hpp"
#include "cli/scan_report.hpp"
#include "fit/svbrdf_comparison.hpp"
#include "fit/svbrdf_material.hpp"
#include "formats/atomic_file.hpp"
#include "formats/json.hpp"
#include "formats/spax_material.hpp"

namespace spax::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Variant {
  std::string name;
  double drop = 0;
  bool fill = true;
  SvbrdfComparison comparison;
  BtfScanResult btf;
  double seconds = 0;
};

}  // namespace

void run_btf_demo(const DemoCapture& demo, ScanOptions options) {
  const std::filesystem::path& work = demo.work;
  options.btf = true, options.keep_store = true;
  options.hold_out = [&](const CalibratedFrame& f) { return demo.held_out.count(f.light) > 0; };
  auto t = std::chrono::steady_clock::now();
  const ScanResult scan = scan_folder(work / "capture", options, demo.quiet);
  const double scan_s = seconds_since(t);
  const Material truth = read_spax(work / "capture" / "truth.spax");
  const Heightfield surface(scan.geometry.raster.width, scan.geometry.raster.height, scan.geometry.raster.pitch_mm, scan.geometry.raster.height_mm);
  const Eigen::MatrixXd sensitivities = band_sensitivities(demo.capture, scan.bands, options.grid);

  std::vector<Variant> variants = {{"all samples, hole filling", 0, true, {}, {}, 0},
                                   {"all samples, no hole filling", 0, false, {}, {}, 0},
                                   {"30 % of samples removed, hole filling", 0.3, true, {}, {}, 0},
                                   {"30 % of samples removed, no hole filling", 0.3, false, {}, {}, 0}};
  for (Variant& v : variants) {
    t = std::chrono::steady_clock::now();
    ScanResult variant = scan;
    if (v.drop == 0 && v.fill) {
      v.btf = scan.btf;
    } else {
      BtfScanOptions o = options.btf_options;
      o.hole_fill = v.fill;
      const SampleStore thinned = v.drop > 0 ? thin_samples(*scan.store, v.drop) : SampleStore{};
      v.btf = scan_btf(v.drop > 0 ? thinned : *scan.store, surface, o);
      variant.material = btf_material(v.btf.compression.btf, scan.geometry.raster, sensitivities, options.grid);
    }
    v.comparison = compare_svbrdf(variant, truth, demo.capture);
    v.seconds = v.drop == 0 && v.fill ? scan.seconds.at("btf") : seconds_since(t);
    if (!demo.quiet)
      std::printf("%-44s held-out relative RMSE %s (smooth texels), %s (all); %.1f s\n", v.name.c_str(), format_fixed(v.comparison.smooth.rerender_rel_rmse, 4).c_str(),
                  format_fixed(v.comparison.all.rerender_rel_rmse, 4).c_str(), v.seconds);
  }
  write_spax(work / "material.spax", scan.material);
  (void)scan_s;
}

}  // namespace spax::cli
