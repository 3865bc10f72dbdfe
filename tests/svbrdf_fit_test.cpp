#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "fit/svbrdf_comparison.hpp"
#include "fit/svbrdf_fit.hpp"
#include "render/svbrdf_ward.hpp"
#include "virtual_scan.hpp"

using namespace spax;

TEST_CASE("SVBRDF scan of the virtual tile: normals and the brushed metal's lobe against the truth, the same for any thread count") {
  Tac7Options o;
  o.resolution = 128, o.turntable_steps = 2, o.white_leds = 16, o.filtered_leds = 0, o.exposures = 2, o.shortest_exposure_s = 0.001;
  const test::VirtualScan scan = test::virtual_scan(o);
  ScanOptions options;
  options.fit.ward.fresnel = true;
  options.hold_out = [](const CalibratedFrame& f) { return f.light == "w5" || f.light == "w11"; };
  const ScanResult r = scan_capture(scan.capture, scan.reader(), options);
  const auto& fitted = dynamic_cast<const SvbrdfWard&>(r.material.primary());
  REQUIRE_NOTHROW(fitted.validate());  // no NaN, every parameter in range
  REQUIRE(r.material.auxiliary.size() == 4);

  const SvbrdfRecovery rec = compare_svbrdf(r, scan.truth, scan.capture).all;
  WARN("normal " << rec.normal_deg_median << "°, α " << rec.alpha_rel_median << ", φ " << rec.phi_deg_median << "° over " << rec.anisotropic_texels
                 << " anisotropic texels, kd ΔE00 " << rec.kd_dE00_mean << ", held-out median relative error " << rec.rerender_rel_median);
  CHECK(rec.texels > 8000);
  CHECK(rec.normal_deg_median < 1.5);
  CHECK(rec.anisotropic_texels > 500);
  CHECK(rec.phi_deg_median < 3.0);
  CHECK(rec.rerender_rel_median < 0.03);

  // One thread gives the very same fit.
  ::setenv("SPAX_THREADS", "1", 1);
  const ScanResult one = scan_capture(scan.capture, scan.reader(), options);
  ::unsetenv("SPAX_THREADS");
  REQUIRE(one.fit.shape.size() == r.fit.shape.size());
  std::size_t differ = 0;
  for (std::size_t t = 0; t < r.fit.shape.size(); ++t)
    differ += one.fit.shape[t].alpha_x != r.fit.shape[t].alpha_x || one.fit.shape[t].frame != r.fit.shape[t].frame || one.fit.kd != r.fit.kd;
  CHECK(differ == 0);
}
