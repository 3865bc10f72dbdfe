// spax's Gray-code decoding against OpenCV 4.6 structured_light::GrayCodePattern (Debian
// libopencv-contrib-dev, a baseline for tests only) on the same 8-bit frames of a virtual view.
#include <catch2/catch.hpp>

#include <opencv2/structured_light/graycodepattern.hpp>

#include "fit/frames/capture_calibration.hpp"
#include "fit/geometry/gray_code_decode.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"

using namespace spax;

TEST_CASE("Gray-code decoding: spax and OpenCV's GrayCodePattern agree on the pixels both decode") {
  Tac7Options o;
  o.resolution = 128, o.turntable_steps = 1, o.white_leds = 1, o.filtered_leds = 0;
  Capture c = tac7_capture_plan(o);
  std::erase_if(c.frames, [](const CaptureFrame& f) { return f.camera != "cam1" || (f.pattern < 0 && !f.dark); });
  const Material tile = builtin_material("tile", {256, 1, nullptr});
  const auto raw = simulate_frames(tile, c, {});
  const CaptureCalibration cal = calibrate_capture(c, [&](std::size_t i) { return raw[i]; });
  const GrayCodePatterns ours(c.projector->width, c.projector->height);
  std::vector<const CalibratedFrame*> by_pattern(ours.count());
  for (const CalibratedFrame& f : cal.frames) by_pattern.at(static_cast<std::size_t>(f.pattern)) = &f;
  std::vector<PatternFrame> frames;
  for (const CalibratedFrame* f : by_pattern) frames.push_back({f->value, f->variance});
  const DecodedView spax_view = decode_gray_code(ours, frames);

  // The same frames as 8-bit images, white at 255.
  const std::size_t w = o.resolution, h = o.resolution;
  float top = 0;
  for (float v : by_pattern[0]->value) top = std::max(top, v);
  auto to8 = [&](const CalibratedFrame& f) {
    cv::Mat m(static_cast<int>(h), static_cast<int>(w), CV_8UC1);
    for (std::size_t p = 0; p < w * h; ++p) m.data[p] = static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * f.value[p] / top), 0L, 255L));
    return m;
  };
  // OpenCV's own pattern set; each of its images is one of spax's (matched by content).
  const cv::Ptr<cv::structured_light::GrayCodePattern> cv_gray = cv::structured_light::GrayCodePattern::create(static_cast<int>(c.projector->width),
                                                                                                               static_cast<int>(c.projector->height));
  std::vector<cv::Mat> generated;
  REQUIRE(cv_gray->generate(generated));
  REQUIRE(generated.size() + 2 == ours.count());
  std::vector<cv::Mat> captured;
  for (const cv::Mat& g : generated) {
    long match = -1;
    for (std::size_t i = 2; i < ours.count() && match < 0; ++i) {
      bool same = true;
      for (std::uint32_t y = 0; y < c.projector->height && same; y += 7)
        for (std::uint32_t x = 0; x < c.projector->width && same; x += 3) same = (g.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) != 0) == ours.lit(i, x, y);
      if (same) match = static_cast<long>(i);
    }
    REQUIRE(match >= 0);
    captured.push_back(to8(*by_pattern[static_cast<std::size_t>(match)]));
  }
  // OpenCV's decoding per pixel, with its shadow mask from the white and black images.
  const cv::Mat white = to8(*by_pattern[0]), black = to8(*by_pattern[1]);
  std::size_t both = 0, same = 0, only_spax = 0, only_cv = 0;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t p = y * w + x;
      const bool lit = white.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) - black.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) > 5;
      cv::Point projector;
      const bool cv_ok = lit && !cv_gray->getProjPixel(captured, static_cast<int>(x), static_cast<int>(y), projector);
      const bool spax_ok = spax_view.state[p] == kDecoded;
      if (cv_ok && spax_ok) {
        ++both;
        same += projector.x == spax_view.column[p] && projector.y == spax_view.row[p];
      }
      only_spax += spax_ok && !cv_ok, only_cv += cv_ok && !spax_ok;
    }
  INFO(both << " pixels decoded by both, " << same << " alike; " << only_spax << " by spax only, " << only_cv << " by OpenCV only");
  REQUIRE(both > 5000);
  CHECK(static_cast<double>(same) / static_cast<double>(both) >= 0.999);
}
