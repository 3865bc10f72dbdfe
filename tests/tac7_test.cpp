#include <catch2/catch.hpp>

#include "formats/capture/capture_manifest.hpp"
#include "render/device/tac7.hpp"
#include "spectral/error.hpp"

using namespace spax;

TEST_CASE("builtin:tac7: counts follow the options and the plan passes the manifest checks") {
  Tac7Options o;
  o.turntable_steps = 3;
  o.exposures = 2;
  const Capture c = tac7_capture_plan(o);
  CHECK(c.cameras.size() == 4);
  CHECK(c.turntable_deg == std::vector<double>{0, 120, 240});
  CHECK(c.lights.size() == 30 + 4);
  CHECK(c.filters.size() == 10);
  CHECK(c.filters.front().centre_nm == 400);
  CHECK(c.filters.back().centre_nm == 700);
  CHECK(c.standards.size() == 4);
  // Per view: 30 LEDs × 2 exposures + 4 LEDs × 10 filters + 40 patterns + dark frames at the 4
  // distinct exposure times (4, 16, 20, 50 ms).
  CHECK(c.frames.size() == 4u * 3 * (60 + 40 + 40 + 4));
  const Capture back = parse_capture_manifest(capture_manifest_xml(c), "manifest.xml");
  CHECK(back.frames.size() == c.frames.size());
  std::size_t dark = 0;
  for (std::size_t i = 0; i < c.frames.size(); ++i) {
    CHECK(back.frames[i].dark == c.frames[i].dark);
    dark += c.frames[i].dark;
  }
  CHECK(dark == 4u * 3 * 4);
}

TEST_CASE("builtin:tac7 geometry: cameras aim at the centre at their inclinations, LEDs on the hemisphere") {
  const Capture c = tac7_capture_plan({});
  const double expected[4] = {5, 22.5, 45, 67.5};
  for (int k = 0; k < 4; ++k) {
    const Pose& p = c.cameras[k].pose;
    const Eigen::Vector3d forward = p.rotation.col(2);
    // The optical axis passes through the holder's centre ...
    CHECK((p.translation + p.translation.norm() * forward).norm() < 1e-9);
    // ... and the camera sits at its inclination from the vertical.
    CHECK(std::acos(p.translation.normalized().z()) * 180 / M_PI == Approx(expected[k]));
    CHECK((p.rotation * p.rotation.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(p.rotation.col(1).z() < 0);  // image y points down in the world
  }
  for (const CaptureLight& l : c.lights) {
    CHECK(l.position.norm() == Approx(400));
    CHECK(l.position.z() > 0);
  }
  Tac7Options bad;
  bad.resolution = 2;
  CHECK_THROWS_AS(tac7_capture_plan(bad), InputError);
}
