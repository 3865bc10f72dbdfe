// Light calibration from reference objects in the images, as RTI and light-dome tools do it:
// each light's direction from its highlight on a mirror sphere, and its intensity from a matte
// white target (a sphere or a card facing the camera) in the same images.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/light_dome/sphere_in_image.hpp"

namespace spax {

struct Highlight {
  Eigen::Vector3d direction;      // unit, toward the light, camera frame
  double x_px = 0, y_px = 0;      // the weighted centre of its blob in the image
  std::size_t pixels = 0;         // in its blob
  std::size_t clipped = 0;        // of those at or above the clipping level
  std::size_t blobs = 0;          // bright blobs on the sphere; more than 1: the others (second reflections) were left out
};

// The light's reflection on a mirror sphere: of the blobs on the sphere above half the way from
// the sphere's median to its brightest value, the one with the most light (a second reflection
// is dimmer or smaller); its direction is the mirror direction at the centre of the highlight's
// light in the image: over the blob and 3 px around it, weights value − the local background
// (partly covered pixels of a small highlight count by their share, a clipped plateau by its
// area). The image centre, not an average of directions: the lens blurs in the image. `image` is one light's image (grey, or the largest
// channel), `clip_level` the value at which the sensor clips. InputError naming `name` if there
// is no highlight: nothing ten robust σ and twice the median above the sphere's median, or a
// bright region wider than 10 % of the sphere (a matte ball, or the wrong mask).
Highlight find_highlight(const GreyImage& image, const SphereInImage& sphere, const std::string& name, float clip_level = 1.0f);

// A matte white reference in the images: a sphere when its mask is a disc, else a flat card
// facing the camera (normal +z).
struct WhiteTarget {
  bool is_sphere = false;
  SphereInImage sphere;
  std::vector<std::size_t> pixels;  // y · width + x, inside the mask (a sphere's shrunk by 2 px)
};

WhiteTarget white_target(const GreyImage& mask, const SphereCamera& camera, const std::string& name);

// The light's intensity on the target in one channel: the median over its pixels of value / cos θi
// (θi from the pixel's normal, only where cos θi > 0.2), so the target's own highlight and
// shadows do not move it. Dividing the image by it makes the target's albedo 1. InputError
// naming `name` if no pixel of the target is lit.
double white_intensity(const WhiteTarget& target, const GreyImage& channel, const Eigen::Vector3d& light, const std::string& name);

}  // namespace spax
