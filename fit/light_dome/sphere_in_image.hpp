// A sphere seen by one camera (a mirror ball or a matte ball in a light-dome capture): the
// camera model, the sphere fitted to the edge of its mask, and the surface normal and mirror
// direction at every pixel, for light calibration (fit/light_dome/light_calibration.hpp).
//
// Pixel (i, j) is the square [i, i + 1) × [j, j + 1), row 0 at the top; the camera frame is
// fit-images' own: x right, y up, z toward the camera, which looks down −z.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spax {

struct SphereCamera {
  bool pinhole = false;           // false: orthographic (parallel rays along −z)
  double focal_px = 0;            // pinhole: focal length in pixels
  std::optional<double> cx, cy;   // pinhole: principal point in pixels; unset, the image centre
};

// A grey image, row 0 at the top (a mask's coverage, or one light's image).
struct GreyImage {
  std::size_t width = 0, height = 0;
  std::vector<float> values;
  float at(std::size_t x, std::size_t y) const { return values[y * width + x]; }
};

struct SphereInImage {
  std::size_t width = 0, height = 0;  // of the image it was found in
  SphereCamera camera;
  // In the camera frame, in units of the sphere's radius for a pinhole camera (centre at
  // distance 1 / sin of the silhouette's half-angle) and in pixels for an orthographic one.
  Eigen::Vector3d centre;
  double radius = 0;
  double image_x = 0, image_y = 0, image_radius_px = 0;  // the silhouette's centre and radius in pixels (approximate for a pinhole)
  double edge_rms_px = 0;                                 // RMS distance of the mask's edge from the fitted silhouette
  std::size_t edge_points = 0;

  // The viewing ray through a point of the image (pixel coordinates): origin and unit direction.
  void ray(double px, double py, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const;
  // The outward unit normal where that ray meets the sphere, or nullopt if it misses.
  std::optional<Eigen::Vector3d> normal_at(double px, double py) const;
  // The direction a mirror sphere reflects toward the camera from there (toward the light).
  std::optional<Eigen::Vector3d> mirror_direction_at(double px, double py) const;
  // Whether the pixel's centre lies inside the silhouette shrunk by `margin_px`.
  bool inside(std::size_t x, std::size_t y, double margin_px = 0) const;
};

// The sphere whose silhouette best fits the edge of `mask` (non-zero inside; a soft, antialiased
// mask is read at its 0.5 level for a sub-pixel edge). InputError naming `name` if the mask is
// empty or is not a disc: more than 5 % of its edge farther than max(1.5 px, 2 % of the radius)
// from the fitted silhouette, or its area more than 5 % from the silhouette's.
SphereInImage sphere_from_mask(const GreyImage& mask, const SphereCamera& camera, const std::string& name);

// The same from edge points in an image of `width` × `height` (what sphere_from_mask fits to its
// mask's edge); `what` names the points' source in the message.
SphereInImage sphere_from_edge(const std::vector<Eigen::Vector2d>& edge, std::size_t width, std::size_t height, const SphereCamera& camera,
                               const std::string& name, const std::string& what);

// The edge points of a mask at its 0.5 level (pixel coordinates), interpolated between each
// pair of 4-neighbours on either side of it.
std::vector<Eigen::Vector2d> mask_edge(const GreyImage& mask);

}  // namespace spax
