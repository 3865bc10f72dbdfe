// builtin:dome and whole objects in the virtual scanner: the plan's layout, the manifest's
// projector positions, and frames that see the object where the device's geometry puts it.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "formats/capture/capture_manifest.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/dome.hpp"
#include "render/device/gray_code.hpp"
#include "render/device/rotlite.hpp"
#include "render/device/virtual_scanner.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/material/object_surface.hpp"

using namespace spax;

TEST_CASE("the dome's plan: cameras on the hemisphere aimed at the volume, a flash each, a projector at seven positions") {
  DomeOptions o;
  o.resolution = 32, o.projector_width = 64, o.projector_height = 48;
  const Capture c = dome_capture_plan(o);
  REQUIRE(c.cameras.size() == 15);
  REQUIRE(c.lights.size() == 15);
  REQUIRE(c.projector);
  CHECK(c.projector->positions.size() == 6);
  const Eigen::Vector3d aim(0, 0, 60);
  std::set<long> azimuths;
  for (const CaptureCamera& cam : c.cameras) {
    const Eigen::Vector3d eye = cam.pose.translation;
    CHECK((eye - aim).norm() == Approx(650).epsilon(1e-9));
    CHECK(eye.z() > aim.z());  // on the upper hemisphere
    // The optical axis (the pose's z column) points at the volume's centre.
    CHECK((cam.pose.rotation.col(2) - (aim - eye).normalized()).norm() < 1e-9);
    CHECK((cam.pose.rotation * cam.pose.rotation.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    azimuths.insert(std::lround(std::atan2(eye.y(), eye.x()) * 180 / M_PI));
  }
  CHECK(azimuths.size() >= 12);  // rings staggered: nearly every camera its own azimuth
  // Five projector positions 15° above the horizon, 60° apart, then two at 70°.
  std::vector<Pose> poses = {c.projector->pose};
  poses.insert(poses.end(), c.projector->positions.begin(), c.projector->positions.end());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d d = (poses[i].translation - aim).normalized();
    CHECK(std::asin(d.z()) * 180 / M_PI == Approx(i < 5 ? 15 : 70).margin(1e-9));
    if (i < 5) CHECK(std::remainder(std::atan2(d.y(), d.x()) * 180 / M_PI - 60.0 * i, 360) == Approx(0).margin(1e-9));
  }
  // Every camera under every flash at two exposures, every pattern at every position, darks.
  const std::size_t patterns = GrayCodePatterns(64, 48).count();
  CHECK(c.frames.size() == 15 * (15 * 2 + 7 * patterns + 3));
  // The manifest keeps the positions and which one lights each pattern frame.
  const Capture back = parse_capture_manifest(capture_manifest_xml(c), "test");
  REQUIRE(back.projector);
  REQUIRE(back.projector->positions.size() == 6);
  CHECK((back.projector->positions[5].translation - c.projector->positions[5].translation).norm() < 1e-9);
  std::size_t positioned = 0;
  for (std::size_t f = 0; f < c.frames.size(); ++f) {
    CHECK(back.frames[f].projector_position == c.frames[f].projector_position);
    positioned += c.frames[f].projector_position == 6;
  }
  CHECK(positioned == 15 * patterns);
  CHECK(back.holder_mm == 0);
}

TEST_CASE("a dome frame sees the sphere where the camera projects it, and a black background elsewhere") {
  DomeOptions o;
  o.resolution = 64, o.cameras = 4, o.projector = false, o.exposures = 1, o.dark_frames = false;
  const Capture c = dome_capture_plan(o);
  BuiltinObjectOptions bo;
  bo.resolution = 96;
  const Object sphere = builtin_object("sphere", bo);
  const ObjectSurface surface(sphere);
  SimulationOptions so;
  so.noise = false;
  // Camera k under its own flash: the sphere (radius 20 at (0, 0, 20)) is lit where it is seen.
  for (std::size_t k = 0; k < c.cameras.size(); ++k) {
    const CaptureFrame& frame = c.frames[k * c.lights.size() + k];
    REQUIRE(frame.light == c.lights[k].id);
    const std::vector<double> e = frame_electrons(surface, Vec3::Zero(), c, frame, so);
    const CaptureCamera& cam = c.cameras[k];
    std::size_t inside = 0, outside = 0;
    for (std::uint32_t py = 0; py < cam.height; ++py)
      for (std::uint32_t px = 0; px < cam.width; ++px) {
        const PixelRay ray = camera_ray(cam, px + 0.5, py + 0.5, 0.0);
        // Distance of the pixel's ray from the sphere's centre, against the radius.
        const Eigen::Vector3d to_centre = Eigen::Vector3d(0, 0, 20) - ray.origin;
        const double miss = (to_centre - to_centre.dot(ray.direction) * ray.direction).norm();
        const double value = e[py * cam.width + px];
        if (miss < 18) {
          CHECK(value > 100);  // seen and lit by the camera's own flash
          ++inside;
        } else if (miss > 22) {
          CHECK(value == 0.0);  // nothing there: the dome is dark
          ++outside;
        }
      }
    CHECK(inside > 30);
    CHECK(outside > 1000);
  }
}

TEST_CASE("the Rotlite-like rig: a stereo head around a projector, an LED arm turned about the axis") {
  RotliteOptions o;
  o.resolution = 32, o.projector_width = 64, o.projector_height = 48;
  const Capture c = rotlite_capture_plan(o);
  REQUIRE(c.cameras.size() == 2);
  REQUIRE(c.lights.size() == 6 * 4);
  REQUIRE(c.projector);
  CHECK(c.turntable_deg.size() == 8);
  // The cameras 150 mm apart, the projector midway, all aimed at the volume's centre.
  const Eigen::Vector3d aim(0, 0, 50);
  CHECK((c.cameras[0].pose.translation - c.cameras[1].pose.translation).norm() == Approx(150).epsilon(1e-12));
  CHECK((0.5 * (c.cameras[0].pose.translation + c.cameras[1].pose.translation) - c.projector->pose.translation).norm() < 1e-9);
  for (const CaptureCamera& cam : c.cameras) CHECK((cam.pose.rotation.col(2) - (aim - cam.pose.translation).normalized()).norm() < 1e-9);
  // Each arm position: the same LEDs turned by 90° about the axis.
  for (std::size_t l = 0; l < 6; ++l) {
    const Eigen::Vector3d a = c.lights[l].position - aim, b = c.lights[6 + l].position - aim;
    CHECK(a.z() == Approx(b.z()));
    CHECK(Eigen::Vector3d(-a.y(), a.x(), a.z()).isApprox(b, 1e-9));
  }
  const std::size_t patterns = GrayCodePatterns(64, 48).count();
  CHECK(c.frames.size() == 8 * 2 * (24 * 2 + patterns + 3));
}
