#include "fit/calibration/marker_detection.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "render/device/holder_markers.hpp"
#include "spectral/error.hpp"

namespace spax {

std::vector<float> marker_image(const Capture& c, const FrameReader& read, const std::string& camera, std::uint32_t step) {
  const CaptureCamera& cam = capture_item(c.cameras, camera, "camera");
  // Each white LED's exposures, shortest first.
  std::map<std::string, std::vector<std::size_t>> by_light;
  for (std::size_t i = 0; i < c.frames.size(); ++i) {
    const CaptureFrame& f = c.frames[i];
    if (f.camera != camera || f.step != step || f.dark || f.pattern >= 0 || !f.filter.empty() || f.light.empty()) continue;
    if (capture_item(c.lights, f.light, "light").kind == "white") by_light[f.light].push_back(i);
  }
  if (by_light.empty()) throw InputError("calibrate: camera " + camera + ", turntable step " + std::to_string(step) + " has no white-LED frame to find markers in");
  const std::size_t n = std::size_t(cam.width) * cam.height;
  const double clip = 0.95 * cam.sensor.max_dn(), black = cam.sensor.black_level;
  std::vector<double> sum(n, 0.0);
  std::vector<std::uint32_t> count(n, 0);
  for (auto& [light, frames] : by_light) {
    std::sort(frames.begin(), frames.end(), [&](std::size_t a, std::size_t b) { return c.frames[a].exposure_s < c.frames[b].exposure_s; });
    std::vector<double> best(n, NAN);  // the longest unclipped exposure wins
    for (const std::size_t i : frames) {
      const std::vector<std::uint16_t> dn = read(i);
      for (std::size_t p = 0; p < n; ++p)
        if (dn[p] < clip) best[p] = (dn[p] - black) / c.frames[i].exposure_s;
    }
    for (std::size_t p = 0; p < n; ++p)
      if (std::isfinite(best[p])) sum[p] += best[p], ++count[p];
  }
  std::vector<float> image(n);
  for (std::size_t p = 0; p < n; ++p) image[p] = count[p] ? static_cast<float>(sum[p] / count[p]) : 0.f;
  return image;
}

std::vector<DetectedMarker> detect_markers(std::span<const float> image, std::uint32_t width, std::uint32_t height, const std::string& dictionary,
                                           const std::vector<int>& wanted) {
  std::vector<float> sorted(image.begin(), image.end());
  const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(0.995 * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  const double white = std::max(1e-12, static_cast<double>(sorted[k]));
  cv::Mat grey(static_cast<int>(height), static_cast<int>(width), CV_8U);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x)
      grey.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) =
          static_cast<std::uint8_t>(std::clamp(255.0 * image[std::size_t(y) * width + x] / white, 0.0, 255.0));

  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(marker_dictionary_code(dictionary, "calibrate"));
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;  // refined below, per marker
  params->minMarkerPerimeterRate = 0.01;                             // small cameras: markers of a few dozen pixels
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dict, corners, ids, params);

  // Each marker refined by aligning its known picture (OpenCV's bitmap, the quiet zone and a
  // cell of holder around it) to the image with OpenCV's ECC under a homography: every pixel of
  // the marker pins the corners, not only the few at them, and gain and offset do not matter.
  cv::Mat linear(static_cast<int>(height), static_cast<int>(width), CV_32F);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) linear.at<float>(static_cast<int>(y), static_cast<int>(x)) = static_cast<float>(image[std::size_t(y) * width + x] / white);
  // The picture: the marker with its border, one quiet cell each side, and half a cell of holder
  // around that (no more: the sample's edge or its shadow may lie beyond).
  const int bits = dict->markerSize, white_cells = bits + 4;
  constexpr int kPixelsPerCell = 8, kMargin = kPixelsPerCell / 2;
  constexpr double kMinCorrelation = 0.75;  // ECC's correlation coefficient; clean markers reach 0.85-0.95
  const int side = white_cells * kPixelsPerCell + 2 * kMargin;
  const float holder = static_cast<float>(kHolderReflectance / kMarkerWhite);
  std::vector<DetectedMarker> out;
  for (std::size_t m = 0; m < ids.size(); ++m) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), ids[m]) == wanted.end()) continue;
    cv::Mat bitmap;
    dict->drawMarker(ids[m], bits + 2, bitmap, 1);
    cv::Mat picture(side, side, CV_32F, cv::Scalar(holder));
    for (int r = 0; r < white_cells; ++r)
      for (int c = 0; c < white_cells; ++c) {
        const bool inside = r >= 1 && c >= 1 && r < white_cells - 1 && c < white_cells - 1;
        const bool lit = !inside || bitmap.at<std::uint8_t>(r - 1, c - 1) > 127;
        picture(cv::Rect(kMargin + c * kPixelsPerCell, kMargin + r * kPixelsPerCell, kPixelsPerCell, kPixelsPerCell)) = cv::Scalar(lit ? 1.f : holder);
      }
    // The border's corners in the picture (pixel centres at integers, as OpenCV's).
    const float lo = kMargin + kPixelsPerCell - 0.5f, hi = kMargin + (white_cells - 1) * kPixelsPerCell - 0.5f;
    const std::vector<cv::Point2f> at = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
    cv::Mat warp = cv::getPerspectiveTransform(at, corners[m]);
    warp.convertTo(warp, CV_32F);
    bool aligned = true;
    double score = 0;
    try {
      score = cv::findTransformECC(picture, linear, warp, cv::MOTION_HOMOGRAPHY, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-7),
                           cv::noArray(), 1);
    } catch (const cv::Exception&) {
      aligned = false;  // ECC did not converge: keep the detector's corners
    }
    std::vector<cv::Point2f> refined = corners[m];
    if (aligned) cv::perspectiveTransform(at, refined, warp);
    // A marker its picture does not match (partly hidden, or shadowed across) is left out: its
    // corners would pull the adjustment by more than the others' noise.
    if (!aligned || score < kMinCorrelation) continue;
    DetectedMarker d;
    d.id = ids[m];
    for (int j = 0; j < 4; ++j) d.corners[j] = Eigen::Vector2d(refined[j].x + 0.5, refined[j].y + 0.5);  // OpenCV's pixel centres are at integers
    out.push_back(d);
  }
  std::sort(out.begin(), out.end(), [](const DetectedMarker& a, const DetectedMarker& b) { return a.id < b.id; });
  return out;
}

}  // namespace spax
