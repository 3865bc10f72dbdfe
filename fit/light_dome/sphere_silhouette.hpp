// A sphere found without a mask: the circle of its silhouette in the images' per-pixel maximum
// (where the mirror ball shows its surroundings against the background), found by OpenCV's
// Hough transform, then the circle (by RANSAC) through the strongest sub-pixel edges along rays
// from its centre.
#pragma once
#include <string>
#include <vector>

#include "fit/light_dome/sphere_in_image.hpp"

namespace spax {

// `images`: one per light, all the same size. InputError naming `name` when no circle is found
// or its edge is not clear over at least 40 % of the rays (then a mask is needed).
SphereInImage sphere_from_silhouette(const std::vector<GreyImage>& images, const SphereCamera& camera, const std::string& name);

}  // namespace spax
