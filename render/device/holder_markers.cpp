#include "render/device/holder_markers.hpp"

#include <opencv2/aruco.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "spectral/error.hpp"

namespace spax {
namespace {

struct NamedDictionary {
  const char* name;
  int code;
};
constexpr NamedDictionary kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},     {"DICT_4X4_100", cv::aruco::DICT_4X4_100},   {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000}, {"DICT_5X5_50", cv::aruco::DICT_5X5_50},     {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},   {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000}, {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},   {"DICT_6X6_250", cv::aruco::DICT_6X6_250},   {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},     {"DICT_7X7_100", cv::aruco::DICT_7X7_100},   {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000}, {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5}, {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10}, {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11}};

}  // namespace

const std::vector<std::string>& marker_dictionary_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const NamedDictionary& d : kDictionaries) v.push_back(d.name);
    return v;
  }();
  return names;
}

int marker_dictionary_code(const std::string& name, const std::string& who) {
  for (const NamedDictionary& d : kDictionaries)
    if (name == d.name) return d.code;
  std::string known;
  for (const NamedDictionary& d : kDictionaries) known += (known.empty() ? "" : ", ") + std::string(d.name);
  throw InputError(who + ": marker dictionary '" + name + "' is not one OpenCV defines (" + known + ")");
}

MarkerBitmap marker_bitmap(const std::string& dictionary, int id) {
  const cv::Ptr<cv::aruco::Dictionary> d = cv::aruco::getPredefinedDictionary(marker_dictionary_code(dictionary, "markers"));
  if (id < 0 || id >= d->bytesList.rows)
    throw InputError("markers: id " + std::to_string(id) + " is not in " + dictionary + " (ids 0.." + std::to_string(d->bytesList.rows - 1) + ")");
  MarkerBitmap b;
  b.cells = d->markerSize + 2;
  cv::Mat image;
  d->drawMarker(id, b.cells, image, 1);  // one pixel per cell
  b.white.resize(std::size_t(b.cells) * b.cells);
  for (int r = 0; r < b.cells; ++r)
    for (int c = 0; c < b.cells; ++c) b.white[std::size_t(r) * b.cells + c] = image.at<std::uint8_t>(r, c) > 127;
  return b;
}

std::array<Eigen::Vector3d, 4> marker_corners(const CaptureMarker& m) {
  // Bitmap columns along +x, rows along −y (a camera looking down sees the marker unmirrored).
  const double h = 0.5 * m.size_mm;
  return {Eigen::Vector3d(m.x_mm - h, m.y_mm + h, 0), Eigen::Vector3d(m.x_mm + h, m.y_mm + h, 0), Eigen::Vector3d(m.x_mm + h, m.y_mm - h, 0),
          Eigen::Vector3d(m.x_mm - h, m.y_mm - h, 0)};
}

double marker_white_side(const CaptureMarker& m, int cells) { return m.size_mm * (cells + 2) / cells; }

HolderPrint::HolderPrint(const Capture& c) {
  for (const CaptureMarker& m : c.markers) {
    Placed p{m, marker_bitmap(c.marker_dictionary, m.id), 0};
    p.half_white = 0.5 * marker_white_side(m, p.bitmap.cells);
    markers_.push_back(std::move(p));
  }
}

std::optional<double> HolderPrint::reflectance(double x, double y) const {
  for (const Placed& p : markers_) {
    const double dx = x - p.marker.x_mm, dy = y - p.marker.y_mm;
    if (std::abs(dx) > p.half_white || std::abs(dy) > p.half_white) continue;
    const double cell = p.marker.size_mm / p.bitmap.cells;
    const double u = (dx + 0.5 * p.marker.size_mm) / cell, v = (0.5 * p.marker.size_mm - dy) / cell;
    if (u < 0 || v < 0 || u >= p.bitmap.cells || v >= p.bitmap.cells) return kMarkerWhite;  // the quiet zone
    const bool white = p.bitmap.white[static_cast<std::size_t>(v) * p.bitmap.cells + static_cast<std::size_t>(u)];
    return white ? kMarkerWhite : kHolderReflectance;
  }
  return std::nullopt;
}

bool HolderPrint::near(double x, double y, double margin) const {
  for (const Placed& p : markers_)
    if (std::abs(x - p.marker.x_mm) <= p.half_white + margin && std::abs(y - p.marker.y_mm) <= p.half_white + margin) return true;
  return false;
}

double sample_square_mm(const Capture& c) {
  double extent = c.holder_mm;
  for (const CaptureStandard& s : c.standards) extent = std::min(extent, 2 * (std::max(std::abs(s.x_mm), std::abs(s.y_mm)) - 0.5 * s.size_mm) - 2);
  if (!c.markers.empty()) {
    const int cells = marker_bitmap(c.marker_dictionary, 0).cells;
    for (const CaptureMarker& m : c.markers)
      extent = std::min(extent, 2 * (std::max(std::abs(m.x_mm), std::abs(m.y_mm)) - 0.5 * marker_white_side(m, cells)) - 2);
  }
  return extent;
}

std::vector<std::string> marker_layout_problems(const Capture& c) {
  std::vector<std::string> problems;
  if (c.markers.empty()) return problems;
  if (c.marker_dictionary.empty()) return {"markers without a dictionary"};
  try {
    marker_dictionary_code(c.marker_dictionary, "markers");
  } catch (const InputError& unknown) {
    return {unknown.what()};
  }
  const int cells = marker_bitmap(c.marker_dictionary, 0).cells;  // every dictionary has id 0
  std::set<int> ids;
  for (std::size_t i = 0; i < c.markers.size(); ++i) {
    const CaptureMarker& m = c.markers[i];
    const std::string who = "marker " + std::to_string(m.id);
    if (!ids.insert(m.id).second) problems.push_back(who + " appears twice");
    try {
      marker_bitmap(c.marker_dictionary, m.id);
    } catch (const InputError& e) {
      problems.push_back(e.what());
    }
    if (!(m.size_mm > 0)) {
      problems.push_back(who + ": size_mm must be positive");
      continue;
    }
    const double half = 0.5 * marker_white_side(m, cells);
    for (std::size_t j = 0; j < i; ++j) {
      const double other = 0.5 * marker_white_side(c.markers[j], cells);
      if (std::abs(m.x_mm - c.markers[j].x_mm) < half + other && std::abs(m.y_mm - c.markers[j].y_mm) < half + other)
        problems.push_back(who + " overlaps marker " + std::to_string(c.markers[j].id));
    }
    for (const CaptureStandard& s : c.standards)
      if (std::abs(m.x_mm - s.x_mm) < half + 0.5 * s.size_mm && std::abs(m.y_mm - s.y_mm) < half + 0.5 * s.size_mm)
        problems.push_back(who + " overlaps standard '" + s.id + "'");
    if (std::max(std::abs(m.x_mm), std::abs(m.y_mm)) + half > 0.5 * c.holder_mm) problems.push_back(who + " reaches past the holder's edge");
  }
  return problems;
}

}  // namespace spax
