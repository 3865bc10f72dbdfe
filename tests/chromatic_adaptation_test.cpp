#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "spectral/chromatic_adaptation.hpp"
#include "spectral/error.hpp"

using namespace spax;

TEST_CASE("every adaptation maps white to white and its reverse undoes it") {
  const Eigen::Vector3d d65(95.047, 100.0, 108.883), a(109.850, 100.0, 35.585);
  for (const std::string& name : adaptation_method_names()) {
    INFO(name);
    const AdaptationMethod m = adaptation_method_by_name(name);
    const Eigen::Matrix3d forward = adaptation_matrix(m, d65, a), back = adaptation_matrix(m, a, d65);
    CHECK((forward * d65 - a).norm() < 1e-10);
    CHECK((back * forward - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((adaptation_matrix(m, d65, d65) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  }
  CHECK_THROWS_AS(adaptation_method_by_name("sharp"), InputError);
}

TEST_CASE("Bradford D65 → D50 matches the published matrix (Lindbloom)") {
  Eigen::Matrix3d expected;
  expected << 1.0478112, 0.0228866, -0.0501270, 0.0295424, 0.9904844, -0.0170491, -0.0092345, 0.0150436, 0.7521316;
  const Eigen::Matrix3d m = adaptation_matrix(AdaptationMethod::Bradford, {0.95047, 1.0, 1.08883}, {0.96422, 1.0, 0.82521});
  CHECK((m - expected).cwiseAbs().maxCoeff() < 5e-7);
}

TEST_CASE("XYZ scaling is a diagonal of white ratios") {
  const Eigen::Matrix3d m = adaptation_matrix(AdaptationMethod::XyzScaling, {0.95, 1.0, 1.09}, {0.96, 1.0, 0.82});
  CHECK(m(0, 0) == Approx(0.96 / 0.95));
  CHECK(m(2, 2) == Approx(0.82 / 1.09));
  CHECK(m(0, 1) == 0.0);
}
