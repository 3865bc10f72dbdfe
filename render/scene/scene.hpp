// What the renderer looks at and with: cameras (orthographic or pinhole, aimed at a surface's
// bounding box from any direction of the sphere around it), and lights (directional or point)
// each with an SPD and an intensity.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "render/material/appearance_surface.hpp"
#include "render/surface/heightfield.hpp"
#include "spectral/spectral_table.hpp"

namespace spax {

struct Light {
  enum class Kind { Directional, Point } kind = Kind::Directional;
  Vec3 direction = Vec3::UnitZ();  // directional: unit vector toward the light
  Vec3 position = Vec3::Zero();    // point: position in mm (heightfield frame)
  SampledSpectrum spd;             // relative SPD; the renderer normalises it to Y = 1
  // Directional: a white diffuser facing the light has Y = intensity. Point: the same at 1 mm
  // distance, falling off with the inverse square of the distance in mm.
  double intensity = 1.0;
};

struct Camera {
  enum class Kind { Orthographic, Pinhole } kind = Kind::Orthographic;
  double theta = 0, phi = 0;  // view direction (toward the camera), radians
  double distance_mm = 0;     // pinhole: the eye's distance from the framed box's centre; 0: automatic
  std::size_t width = 256, height = 256;
  // What the image frames, in the heightfield's frame (mm): its bounding box unless given, so
  // two materials covering the same place can be rendered pixel for pixel alike.
  struct Box {
    Vec3 low, high;
  };
  std::optional<Box> frame;
};

// Primary ray through pixel centre (px + ½, py + ½); row 0 is the top of the image.
class CameraRays {
public:
  CameraRays(const Camera& camera, const TriangleMesh::Box& bounds);
  CameraRays(const Camera& camera, const Heightfield& heightfield);
  Ray ray(std::size_t px, std::size_t py) const { return ray_at(static_cast<double>(px) + 0.5, static_cast<double>(py) + 0.5); }
  // Through the point (x, y) of the image in pixels: (0, 0) its top left corner.
  Ray ray_at(double x, double y) const;

private:
  Camera camera_;
  Vec3 centre_, back_, right_, up_;
  double half_width_, half_height_, distance_;
};

// Throws InputError for non-finite or non-positive intensities and empty images, and on a
// heightfield (not a closed object) for views and lights below its horizon; on an object for a
// view from outside [0°, 180°], a point light inside its bounds, or a pinhole inside them.
void validate_scene(const Camera& camera, const std::vector<Light>& lights, const AppearanceSurface& surface);

}  // namespace spax
