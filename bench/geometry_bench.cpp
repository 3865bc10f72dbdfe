// Structured-light throughput: Gray-code decoding of one view in Mpixel/s (all 40 HDR pattern
// frames of an 848×480 projector read per pixel) against OpenCV 4.6's GrayCodePattern on the
// same frames as 8-bit images, and triangulation in points/s, at SIZE² camera pixels (default
// 2048²) looking at the holder plane of builtin:tac7.
#include <cmath>
#include <cstdio>
#include <string>

#include <opencv2/structured_light/graycodepattern.hpp>

#include "bench/bench.hpp"
#include "fit/geometry/gray_code_decode.hpp"
#include "fit/geometry/triangulation.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/tac7.hpp"
#include "spectral/parallel.hpp"

namespace spax::bench {

int geometry(int argc, char** argv) {
  Tac7Options o;
  o.resolution = argc > 1 ? static_cast<std::uint32_t>(std::stoul(argv[1])) : 2048;
  o.turntable_steps = 1;
  const Capture c = tac7_capture_plan(o);
  const CaptureCamera& cam = c.cameras[1];
  const CaptureProjector& pr = *c.projector;
  const GrayCodePatterns patterns(pr.width, pr.height);
  const std::size_t pixels = std::size_t(cam.width) * cam.height;
  // Which projector pixel each camera pixel sees on the plane z = 0 (−1: none).
  std::vector<std::int32_t> col(pixels, -1), row(pixels, -1);
  for (std::uint32_t y = 0; y < cam.height; ++y)
    for (std::uint32_t x = 0; x < cam.width; ++x) {
      Eigen::Vector3d q;
      if (!hit_holder_plane(camera_ray(cam, x + 0.5, y + 0.5, 0), q)) continue;
      const Eigen::Vector3d local = pr.pose.rotation.transpose() * (q - pr.pose.translation);
      const double u = pr.focal_px * local.x() / local.z() + pr.cx, v = pr.focal_px * local.y() / local.z() + pr.cy;
      if (local.z() <= 0 || u < 0 || v < 0 || u >= pr.width || v >= pr.height) continue;
      col[std::size_t(y) * cam.width + x] = static_cast<std::int32_t>(u), row[std::size_t(y) * cam.width + x] = static_cast<std::int32_t>(v);
    }
  std::vector<std::vector<float>> value(patterns.count(), std::vector<float>(pixels)), variance(patterns.count(), std::vector<float>(pixels));
  for (std::size_t i = 0; i < patterns.count(); ++i)
    for (std::size_t p = 0; p < pixels; ++p) {
      const bool lit = col[p] >= 0 && patterns.lit(i, static_cast<std::uint32_t>(col[p]), static_cast<std::uint32_t>(row[p]));
      value[i][p] = lit ? 5000.0f : 100.0f, variance[i][p] = lit ? 5000.0f : 100.0f;
    }
  std::vector<PatternFrame> frames;
  for (std::size_t i = 0; i < patterns.count(); ++i) frames.push_back({value[i], variance[i]});

  decode_gray_code(patterns, frames);  // warm-up
  double decode_s = 1e30;
  DecodedView decoded;
  for (int r = 0; r < 3; ++r) {
    Stopwatch w;
    decoded = decode_gray_code(patterns, frames);
    decode_s = std::min(decode_s, w.seconds());
  }
  // OpenCV: its own pattern order (matched by content), 8-bit images, getProjPixel per pixel
  // (its decode() is for a stereo pair); one thread, as OpenCV runs it.
  const cv::Ptr<cv::structured_light::GrayCodePattern> cv_gray = cv::structured_light::GrayCodePattern::create(static_cast<int>(pr.width),
                                                                                                               static_cast<int>(pr.height));
  std::vector<cv::Mat> generated, images;
  cv_gray->generate(generated);
  for (const cv::Mat& g : generated) {
    std::size_t match = 0;
    for (std::size_t i = 2; i < patterns.count() && match == 0; ++i) {
      bool same = true;
      for (std::uint32_t y = 0; y < pr.height && same; y += 5)
        for (std::uint32_t x = 0; x < pr.width && same; x += 3) same = (g.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) != 0) == patterns.lit(i, x, y);
      if (same) match = i;
    }
    cv::Mat m(static_cast<int>(cam.height), static_cast<int>(cam.width), CV_8UC1);
    for (std::size_t p = 0; p < pixels; ++p) m.data[p] = value[match][p] > 1000 ? 200 : 8;
    images.push_back(m);
  }
  Stopwatch cv_timer;
  std::size_t cv_decoded = 0, agree = 0;
  for (std::uint32_t y = 0; y < cam.height; ++y)
    for (std::uint32_t x = 0; x < cam.width; ++x) {
      const std::size_t p = std::size_t(y) * cam.width + x;
      if (decoded.state[p] == kShadowed) continue;  // the same shadow mask for both
      cv::Point q;
      if (cv_gray->getProjPixel(images, static_cast<int>(x), static_cast<int>(y), q)) continue;
      ++cv_decoded;
      agree += q.x == decoded.column[p] && q.y == decoded.row[p];
    }
  const double cv_s = cv_timer.seconds();

  Stopwatch t;
  const std::vector<SurfacePoint> points = triangulate_view(c, cam, 0, decoded);
  const double triangulate_s = t.seconds();
  std::printf("geometry: one view of builtin:tac7 cam1 at %u², projector %ux%u (%zu patterns), %u threads\n", cam.width, pr.width, pr.height,
              patterns.count(), default_thread_count());
  std::printf("  decode       : %.3f s  %8.1f Mpixel/s  (%zu decoded)\n", decode_s, pixels / decode_s / 1e6, decoded.decoded);
  std::printf("  OpenCV 4.6   : %.3f s  %8.1f Mpixel/s  (getProjPixel, 8-bit; %zu decoded, %.4f %% alike) → spax %.1f× faster\n", cv_s,
              pixels / cv_s / 1e6, cv_decoded, 100.0 * agree / std::max<std::size_t>(cv_decoded, 1), cv_s / decode_s);
  std::printf("  triangulate  : %.3f s  %8.2f Mpoints/s (%zu points)\n", triangulate_s, points.size() / triangulate_s / 1e6, points.size());
  std::printf("{\"bench\":\"geometry\",\"side\":%u,\"threads\":%u,\"decode_mpixel_per_s\":%.2f,\"opencv_decode_mpixel_per_s\":%.2f,"
              "\"triangulate_mpoints_per_s\":%.3f}\n",
              cam.width, default_thread_count(), pixels / decode_s / 1e6, pixels / cv_s / 1e6, points.size() / triangulate_s / 1e6);
  return 0;
}

}  // namespace spax::bench
