// Normals of an object's cloud: each point's from the plane through its neighbours on its own
// side of the surface (PCA: the covariance's smallest eigenvector; the side is the cameras', so
// that a thin wall's two sides are not fitted as one), turned toward the camera that saw the point
// (not by a spanning tree, which flips whole patches on thin parts), then averaged with its neighbours'
// (Rotlite averages within 0.5 mm "because their stability is essential for reflectance
// estimation").
#pragma once
#include <vector>

#include <Eigen/Core>

#include "fit/geometry/triangulation.hpp"

namespace spax {

struct NormalOptions {
  double radius_mm = 1.5;     // the neighbourhood of the plane fit (doubled, up to twice, until it holds 8 points)
  double smoothing_mm = 0.5;  // the neighbourhood averaged afterwards (0: none)
};

// `eyes[v]`: the centre of view v's camera in the cloud's frame (SurfacePoint::view indexes it).
// A point whose neighbourhood stays too small gets the direction toward its camera.
std::vector<Eigen::Vector3f> cloud_normals(const std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3d>& eyes, const NormalOptions& options = {});

// Each point moved onto the plane fitted to its neighbours within `radius_mm` on its own side
// (as cloud_normals; a first-order moving-least-squares projection): the triangulation's noise
// across the surface averaged away, at a bias of about r²/(2R) on a surface of radius R (17 µm
// for 1 mm on the vase's 30 mm belly). Points with fewer than 8 neighbours stay.
void project_onto_local_planes(std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3d>& eyes, double radius_mm);

}  // namespace spax
