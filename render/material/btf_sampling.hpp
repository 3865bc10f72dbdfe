// A BTF's direction sampling: rings of equal inclination (Bonn's "Dome 1", or any ring set), and
// the interpolation of a direction between the sampled ones: linear in inclination between the
// two rings that bracket it, linear in azimuth between the two neighbours on each ring.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "render/brdf/local_frame.hpp"

namespace spax {

// Directions as Bonn stores them: (θ, φ) in radians, θ from the normal.
struct BtfDirection {
  float theta = 0, phi = 0;
};

struct DirectionRing {
  double theta_deg = 0;
  std::uint32_t count = 1;
  double offset_deg = 0;  // azimuth of the first direction
};

// Bonn's "Dome 1": 151 directions on ten rings (REFERENCE.md §6).
std::vector<DirectionRing> dome1_rings();
std::vector<BtfDirection> ring_directions(const std::vector<DirectionRing>& rings);
inline std::vector<BtfDirection> dome1_directions() { return ring_directions(dome1_rings()); }

inline Vec3 direction_vector(const BtfDirection& d) { return spherical_direction(d.theta, d.phi); }

// Up to four sampled directions and weights (summing to 1).
struct DirectionWeights {
  std::array<std::uint32_t, 4> index{};
  std::array<float, 4> weight{};
  int count = 0;
};

class DirectionInterpolation {
public:
  // InputError if the directions are not on rings (two directions of one inclination, within
  // 0.01°, form a ring) or are not in the upper hemisphere.
  explicit DirectionInterpolation(const std::vector<BtfDirection>& directions);
  // For a direction in the local frame; outside the rings' inclinations, on the nearest ring.
  DirectionWeights weights(const Vec3& direction) const;

  struct Ring {
    double theta = 0;
    std::vector<std::pair<double, std::uint32_t>> by_phi;  // sorted azimuths in [0, 2π), direction index
  };
  // By rising inclination (the viewer's shader walks the same tables).
  const std::vector<Ring>& rings() const { return rings_; }

private:
  void ring_weights(const Ring& ring, double phi, float scale, DirectionWeights& out) const;
  std::vector<Ring> rings_;
};

}  // namespace spax
