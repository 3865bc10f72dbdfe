// What every fitted model needs to become a Material's maps: where a texel that could not be
// fitted takes its values from, and a holder-frame shading frame in the heightfield's surface
// frame (the renderer's convention: tangent = the surface's x axis projected, turned by φ).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/surface/heightfield.hpp"

namespace spax {

// For every texel, the nearest texel with `has` set (4-neighbour breadth-first order, so ties
// resolve the same way every run); −1 if there is none at all.
std::vector<std::int64_t> nearest_source(std::size_t width, std::size_t height, const std::vector<std::uint8_t>& has);

struct SurfaceShading {
  Eigen::Vector3f normal;  // facing up (z > 0.05), else (0, 0, 1)
  float phi;               // of `tangent` about it
};
// normal and tangent in the holder frame → the surface frame of `hf` at texel t.
SurfaceShading surface_shading(const Heightfield& hf, std::size_t t, const Eigen::Vector3d& normal, const Eigen::Vector3d& tangent);

}  // namespace spax
