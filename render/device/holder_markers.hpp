// The holder's ArUco markers: their bitmaps from OpenCV's predefined dictionaries, where their
// corners are in the holder frame, and what the holder's print reflects at a point. Shared by
// the virtual scanner (which paints them) and the calibration (which finds them).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/device/capture.hpp"

namespace spax {

inline constexpr double kHolderReflectance = 0.05;  // black anodised aluminium
inline constexpr double kMarkerWhite = 0.85;        // the marker's white print and its quiet zone

// The OpenCV predefined dictionaries by their enum names (DICT_4X4_50, …, DICT_APRILTAG_36h11).
const std::vector<std::string>& marker_dictionary_names();
// The dictionary's OpenCV enum value; InputError naming `who` and the known names otherwise.
int marker_dictionary_code(const std::string& name, const std::string& who);

// One marker's cells, its one-cell black border included: cells × cells, row-major, 1 = white.
struct MarkerBitmap {
  int cells = 0;
  std::vector<std::uint8_t> white;
};
// InputError when the dictionary is unknown or the id beyond its codes.
MarkerBitmap marker_bitmap(const std::string& dictionary, int id);

// The corners of a marker's black border in the holder frame (z = 0), in OpenCV's order: the
// bitmap's top left, top right, bottom right, bottom left.
std::array<Eigen::Vector3d, 4> marker_corners(const CaptureMarker& marker);

// The side of a marker's white square (the marker and a one-cell quiet zone around it).
double marker_white_side(const CaptureMarker& marker, int cells);

class HolderPrint {
public:
  // InputError when the capture names markers of an unknown dictionary or id.
  explicit HolderPrint(const Capture& capture);
  bool empty() const { return markers_.empty(); }
  // The reflectance at holder point (x, y) when it lies on a marker's white square.
  std::optional<double> reflectance(double x, double y) const;
  // Whether (x, y) lies within `margin` mm of some marker's white square.
  bool near(double x, double y, double margin) const;

private:
  struct Placed {
    CaptureMarker marker;
    MarkerBitmap bitmap;
    double half_white;
  };
  std::vector<Placed> markers_;
};

// The side of the square about the holder's centre that is clear of the standards and the
// markers' white squares (1 mm to spare on each side): where the sample lies.
double sample_square_mm(const Capture& capture);

// Problems with a capture's markers (unknown dictionary, unknown or repeated ids, a size that
// is not positive, white squares that overlap each other or a standard), one line each.
std::vector<std::string> marker_layout_problems(const Capture& capture);

}  // namespace spax
