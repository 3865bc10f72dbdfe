// The parts the built-in devices are made of: a pose looking at a point, points on a sphere
// around the device's centre, and the monochrome machine-vision camera (sensor and QE) every
// built-in device uses.
#pragma once
#include <initializer_list>
#include <string>
#include <vector>

#include "render/device/capture.hpp"

namespace spax {

// A pose at `eye` looking at `target`, OpenCV axes (x right, y down, z forward), image "up"
// toward +z (toward +y when looking straight down or up).
Pose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target = Eigen::Vector3d::Zero());
// The point at this radius, inclination from +z and azimuth from +x (radians).
Eigen::Vector3d on_sphere(double radius, double inclination, double azimuth);
// A monochrome CMOS camera: 2.5 e⁻/DN, 2.5 e⁻ read noise, 12 bits (full well ≈ 4000 DN), a broad
// QE peaking near 530 nm; square pixels of 3.45 µm, principal point at the centre.
CaptureCamera machine_vision_camera(const std::string& id, std::uint32_t resolution, double focal_px, const Pose& pose);
// A wheel of `count` interference filters, 30 nm FWHM, centres evenly over 400–700 nm (550 nm
// for one), peak transmission 0.9, Gaussian in shape; ids "f<centre nm>".
std::vector<CaptureFilter> filter_wheel(std::uint32_t count);
// A Gray-code projector of width × height pixels whose field is 2 × half_field_mm wide at
// distance_mm, principal point at the centre, black level 2 %.
CaptureProjector gray_code_projector(std::uint32_t width, std::uint32_t height, double distance_mm, double half_field_mm, const Pose& pose,
                                     double ambient);
// The distinct exposure times of a view's dark frames: the brackets (`exposures` ×4 apart from
// `shortest`) and any others given (0 is left out), ascending.
std::vector<double> dark_frame_times(std::uint32_t exposures, double shortest, std::initializer_list<double> others);
// A sampled spectrum of f(nm, a, b) from start to end nm in steps.
SampledSpectrum sampled_spectrum(const char* name, double start, double end, double step, double (*f)(double, double, double), double a, double b);

}  // namespace spax
