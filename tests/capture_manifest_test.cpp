#include <catch2/catch.hpp>

#include "formats/capture/capture_manifest.hpp"
#include "spectral/error.hpp"

using namespace spax;
using Catch::Matchers::Contains;

namespace {
Capture small_capture() {
  Capture c;
  c.device = "test-rig";
  c.truth = "truth.spax";
  CaptureCamera k;
  k.id = "cam0";
  k.width = 64, k.height = 48, k.focal_px = 120, k.cx = 32, k.cy = 24, k.k1 = -0.01, k.pixel_um = 3.45;
  k.pose.translation = Eigen::Vector3d(0, -50, 300);
  k.qe = {"qe", {400, 550, 700}, {0.4, 0.7, 0.3}};
  c.cameras.push_back(k);
  c.turntable_deg = {0, 180};
  c.lights.push_back({"w0", "white", Eigen::Vector3d(100, 0, 200), {"spd", {400, 700}, {1, 2}}, 1.5});
  c.filters.push_back({"f550", 550, 30, {"t", {500, 550, 600}, {0, 0.9, 0}}});
  c.projector = CaptureProjector{64, 32, 80, 32, 16, {}, 0.02, 0.01, "gray-code"};
  c.standards.push_back({"s97", {"r", {400, 700}, {0.97, 0.97}}, 60, 60, 10});
  c.frames.push_back({"cam0_step0.tif", 0, "cam0", "w0", "", 0, 0.01, -1});
  c.frames.push_back({"cam0_step0.tif", 1, "cam0", "w0", "f550", 1, 0.02, -1});
  c.frames.push_back({"cam0_step0.tif", 2, "cam0", "", "", 0, 0.005, 5});
  return c;
}

std::string report(const std::string& text) {
  try {
    parse_capture_manifest(text, "manifest.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

void replace(std::string& s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("capture manifests round-trip") {
  const Capture c = small_capture();
  const std::string xml = capture_manifest_xml(c);
  const Capture back = parse_capture_manifest(xml, "manifest.xml");
  CHECK(capture_manifest_xml(back) == xml);
  CHECK(back.cameras[0].k1 == -0.01);
  CHECK(back.cameras[0].pose.translation.z() == 300);
  CHECK(back.frames[2].pattern == 5);
  CHECK(back.projector->black_level == 0.02);
  CHECK(back.projector->ambient == 0.01);
  CHECK(back.truth == "truth.spax");
}

TEST_CASE("every manifest problem is listed in one report, with its line") {
  std::string xml = capture_manifest_xml(small_capture());
  replace(xml, "focal_px=\"120\"", "focal_px=\"-3\"");
  replace(xml, "gain_e_per_dn=\"0.5\"", "gain_e_per_dn=\"nan\"");
  replace(xml, "values=\"0.4 0.7 0.3\"", "values=\"0.4 1.7 0.3\"");
  replace(xml, "kind=\"white\"", "kind=\"ultraviolet\"");
  replace(xml, "camera=\"cam0\" step=\"1\"", "camera=\"cam9\" step=\"7\"");
  replace(xml, "filter=\"f550\"", "filter=\"f999\"");
  replace(xml, "pattern=\"5\"", "pattern=\"99\"");
  replace(xml, "exposure_s=\"0.01\"", "exposure_s=\"0\"");
  replace(xml, "<standard id=\"s97\"", "<standard id=\"s97\" ");  // harmless
  replace(xml, "r=\"1 0 0 0 1 0 0 0 1\" t_mm=\"0 -50 300\"", "r=\"2 0 0 0 1 0 0 0 1\" t_mm=\"0 -50 300\"");
  const std::string e = report(xml);
  INFO(e);
  CHECK_THAT(e, Contains("manifest.xml: 10 problems"));
  for (const char* piece : {"camera 'cam0': focal_px = -3", "gain_e_per_dn = 'nan'", "<qe> value 1.7 at 550 nm", "kind must be white or colour",
                            "unknown camera 'cam9'", "turntable step 7 but only 2 angles", "unknown filter 'f999'",
                            "pattern 99 beyond the projector's 24", "exposure_s = 0 is outside (0, 3600]", "not a rotation", "line "})
    CHECK_THAT(e, Contains(piece));
}

TEST_CASE("a manifest without cameras, frames or turntable, and a newer major") {
  CHECK_THAT(report("<capture major=\"1\"/>"), Contains("no <camera>") && Contains("no <turntable>") && Contains("no <frame>"));
  CHECK_THAT(report("<capture major=\"2\"/>"), Contains("version 2"));
  CHECK_THAT(report("<nonsense/>"), Contains("expected <capture>"));
  CHECK_THAT(report("<capture"), Contains("XML line"));
}
