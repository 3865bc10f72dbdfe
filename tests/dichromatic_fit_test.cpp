#include <catch2/catch.hpp>

#include <cmath>

#include "fit/dichromatic/dichromatic_fit.hpp"

using namespace spax;

namespace {

// One texel seen from a fixed view under lights on a dense hemisphere grid, f = kd/π + Ks (n·h)^Ke.
SampleStore blinn_phong_texel(double kd, double ks, double ke, const Eigen::Vector3d& view) {
  SampleStore store;
  store.width = store.height = 1;
  store.bands.push_back({"white", "", 0});
  const Eigen::Vector3d n(0, 0, 1), o = view.normalized();
  for (double theta = 2; theta < 80; theta += 2.5)
    for (double phi = 0; phi < 360; phi += 7.5) {
      const Eigen::Vector3d i(std::sin(theta * M_PI / 180) * std::cos(phi * M_PI / 180), std::sin(theta * M_PI / 180) * std::sin(phi * M_PI / 180),
                              std::cos(theta * M_PI / 180));
      const double f = kd / M_PI + ks * std::pow(n.dot((i + o).normalized()), ke);
      store.samples.push_back({i.cast<float>(), o.cast<float>(), static_cast<float>(M_PI * f * i.z()), 1.0f, 0});
    }
  store.offsets = {0, store.samples.size()};
  return store;
}

}  // namespace

TEST_CASE("dichromatic fit: kd, Ks and Ke of a Blinn-Phong texel") {
  PhotometricNormals normal{{Eigen::Vector3f::UnitZ()}, {0.5f}, {1}, {0.0f}, {0.0f}};
  for (const double ke : {20.0, 80.0, 300.0}) {
    const SampleStore store = blinn_phong_texel(0.4, 0.8, ke, {0.3, -0.2, 1});
    const DichromaticFit fit = fit_dichromatic(store, normal, 0);
    REQUIRE(fit.solved[0]);
    INFO("Ke " << ke << ": kd " << fit.kd[0] << ", Ks " << fit.ks[0] << ", Ke " << fit.ke[0]);
    CHECK(fit.kd[0] == Approx(0.4).epsilon(0.05));
    CHECK(fit.ke[0] == Approx(ke).epsilon(0.1));
    CHECK(fit.ks[0] == Approx(0.8).epsilon(0.1));
  }
  // No highlight: Lambertian.
  const DichromaticFit matte = fit_dichromatic(blinn_phong_texel(0.4, 0.0, 50, {0, 0, 1}), normal, 0);
  CHECK(matte.kd[0] == Approx(0.4).epsilon(1e-5));
  CHECK(matte.ks[0] == 0.0f);
}
