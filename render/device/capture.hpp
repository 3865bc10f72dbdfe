// Capture: what a scanner (real or virtual) recorded — the device (cameras with intrinsics,
// pose and sensor; turntable; lights; filter wheel; projector; reflectance standards) and the
// list of frames. formats/capture/capture_manifest.hpp reads and writes it as manifest.xml.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spectral/error.hpp"
#include "spectral/camera/sensor.hpp"
#include "spectral/spectral_table.hpp"

namespace spax {

// x_holder = rotation · x_device + translation (mm): the device's frame in the sample-holder frame.
struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

struct CaptureCamera {
  std::string id;
  std::uint32_t width = 0, height = 0;
  double focal_px = 0, cx = 0, cy = 0, k1 = 0, k2 = 0;  // pinhole + radial distortion
  double pixel_um = 0;
  double vignetting = 0;  // 0: none; 1: the natural cos⁴ fall-off away from the optical axis
  Pose pose;  // camera frame: x right, y down, z forward (OpenCV convention)
  SensorModel sensor;
  SampledSpectrum qe;  // quantum efficiency, 0..1
  // A radiometric calibration made beforehand (a dome calibrated with a white standard once, as
  // it has none in view while it measures): the photo-electrons per second a white diffuser
  // facing the capture's first white light at 400 mm gives this camera. Frames with no standard
  // in view are scaled by it (times their band over that light's, and the light's intensity);
  // 0: none (standards in view scale every frame).
  double white_e_per_s = 0;
};

struct CaptureLight {
  std::string id;
  std::string kind;  // "white" or "colour" (behind the filter wheel)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm, holder frame
  SampledSpectrum spd;
  double intensity = 1;  // relative
};

struct CaptureFilter {
  std::string id;
  double centre_nm = 0, fwhm_nm = 0;
  SampledSpectrum transmission;
};

struct CaptureProjector {
  std::uint32_t width = 0, height = 0;
  double focal_px = 0, cx = 0, cy = 0;
  Pose pose;
  double black_level = 0;  // fraction of white the projector emits when "off"
  double ambient = 0;      // room light during pattern frames, as a fraction of a white LED at 400 mm
  std::string patterns = "gray-code";
  // Where else the projector is moved to (the Bonn DOME moves one projector to 5–8 positions): a
  // frame's projector_position k > 0 is lit from positions[k − 1], 0 from `pose`.
  std::vector<Pose> positions;
};

struct CaptureStandard {
  std::string id;
  SampledSpectrum reflectance;
  double x_mm = 0, y_mm = 0, size_mm = 0;  // square patch centred at (x, y) on the holder
};

// A square ArUco marker printed on the holder (holder frame, z = 0), on a white square one cell
// wider on every side (the quiet zone detection needs on a dark holder). Its bitmap's columns run
// along +x and its rows along −y, so a camera looking down sees it unmirrored.
struct CaptureMarker {
  int id = 0;
  double x_mm = 0, y_mm = 0, size_mm = 0;  // centre and side of the marker's black border
};

// The turntable's axis in the device frame, which is the holder frame at angle 0: the holder
// turns about the line through `point` along `direction` (nominally the holder's own z axis).
struct TurntableAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

struct CaptureFrame {
  std::string file;
  std::uint32_t subimage = 0;
  std::string camera, light, filter;  // filter empty: no filter (white LEDs)
  std::uint32_t step = 0;             // turntable step
  double exposure_s = 0;
  int pattern = -1;                   // projector pattern index, −1 when the projector is off
  bool dark = false;                  // a dark frame: no light, no pattern (light empty, pattern −1)
  std::uint32_t projector_position = 0;  // which of the projector's positions lights a pattern frame (0: its pose)
};

struct Capture {
  std::string device;
  // The square sample holder on the turntable, centred on its axis; 0: none (an object standing
  // in the dark, as in a dome).
  double holder_mm = 140;
  std::vector<CaptureCamera> cameras;
  std::vector<double> turntable_deg;
  TurntableAxis turntable_axis;
  std::vector<CaptureLight> lights;
  std::vector<CaptureFilter> filters;
  std::optional<CaptureProjector> projector;
  std::vector<CaptureStandard> standards;
  std::string marker_dictionary;  // an OpenCV predefined dictionary (e.g. DICT_4X4_50); empty: no markers
  std::vector<CaptureMarker> markers;
  std::vector<CaptureFrame> frames;
  std::string truth;  // ground-truth material file of a simulated capture, relative to the folder
  // The folder the frame files are in, relative to the manifest's folder (empty: that folder):
  // a calibrated manifest written elsewhere still finds its capture's frames.
  std::string frames_folder;
};

// The camera, light or filter with this id; InputError naming the kind and id otherwise.
template <typename T>
const T& capture_item(const std::vector<T>& items, const std::string& id, const char* kind) {
  for (const T& item : items)
    if (item.id == id) return item;
  throw InputError(std::string("capture: unknown ") + kind + " '" + id + "'");
}

// The projector's pose at one of its positions (0: its pose); InputError past the positions.
inline const Pose& projector_pose(const Capture& capture, std::uint32_t position) {
  if (!capture.projector) throw InputError("capture: a pattern frame but no projector");
  if (position == 0) return capture.projector->pose;
  if (position > capture.projector->positions.size())
    throw InputError("capture: projector position " + std::to_string(position) + " of " + std::to_string(capture.projector->positions.size() + 1));
  return capture.projector->positions[position - 1];
}
// The projector's pose for a pattern frame.
inline const Pose& projector_pose_of(const Capture& capture, const CaptureFrame& frame) { return projector_pose(capture, frame.projector_position); }

}  // namespace spax
