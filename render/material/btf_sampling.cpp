#include "render/material/btf_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

std::vector<DirectionRing> dome1_rings() {
  return {{0, 1, 0}, {11, 6, 15}, {23.5, 12, 0}, {30, 12, 15}, {37.5, 12, 0}, {45, 18, 0}, {52.5, 18, 7.5}, {60, 24, 0}, {67.5, 24, 7.5}, {75, 24, 0}};
}

std::vector<BtfDirection> ring_directions(const std::vector<DirectionRing>& rings) {
  std::vector<BtfDirection> d;
  for (const DirectionRing& r : rings)
    for (std::uint32_t k = 0; k < r.count; ++k)
      d.push_back({static_cast<float>(r.theta_deg * M_PI / 180), static_cast<float>((r.offset_deg + 360.0 * k / r.count) * M_PI / 180)});
  return d;
}

DirectionInterpolation::DirectionInterpolation(const std::vector<BtfDirection>& directions) {
  if (directions.empty()) throw InputError("direction sampling: no directions");
  std::vector<std::uint32_t> order(directions.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    order[i] = i;
    if (!(directions[i].theta >= 0 && directions[i].theta < M_PI / 2) || !std::isfinite(directions[i].phi))
      throw InputError("direction sampling: direction " + std::to_string(i) + " is not in the upper hemisphere");
  }
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return directions[a].theta < directions[b].theta; });
  const double tolerance = 0.01 * M_PI / 180;
  for (std::uint32_t i : order) {
    const double theta = directions[i].theta;
    if (rings_.empty() || theta - rings_.back().theta > tolerance) rings_.push_back({theta, {}});
    double phi = std::fmod(static_cast<double>(directions[i].phi), 2 * M_PI);
    if (phi < 0) phi += 2 * M_PI;
    rings_.back().by_phi.emplace_back(phi, i);
  }
  for (Ring& r : rings_) std::sort(r.by_phi.begin(), r.by_phi.end());
}

void DirectionInterpolation::ring_weights(const Ring& ring, double phi, float scale, DirectionWeights& out) const {
  const auto& p = ring.by_phi;
  if (p.size() == 1 || ring.theta < 1e-6) {  // one direction (the pole): azimuth does not matter
    out.index[out.count] = p.front().second, out.weight[out.count++] = scale;
    return;
  }
  // The neighbours below and above phi, around the circle.
  auto above = std::upper_bound(p.begin(), p.end(), std::pair{phi, ~std::uint32_t{0}});
  const auto& hi = above == p.end() ? p.front() : *above;
  const auto& lo = above == p.begin() ? p.back() : *(above - 1);
  double span = hi.first - lo.first, along = phi - lo.first;
  if (span <= 0) span += 2 * M_PI;
  if (along < 0) along += 2 * M_PI;
  const float t = static_cast<float>(std::clamp(along / span, 0.0, 1.0));
  out.index[out.count] = lo.second, out.weight[out.count++] = scale * (1 - t);
  out.index[out.count] = hi.second, out.weight[out.count++] = scale * t;
}

DirectionWeights DirectionInterpolation::weights(const Vec3& d) const {
  const double theta = std::acos(std::clamp(d.z() / std::max(d.norm(), 1e-300), -1.0, 1.0));
  double phi = std::atan2(d.y(), d.x());
  if (phi < 0) phi += 2 * M_PI;
  DirectionWeights out;
  auto upper = std::upper_bound(rings_.begin(), rings_.end(), theta, [](double t, const Ring& r) { return t < r.theta; });
  if (upper == rings_.begin()) {
    ring_weights(rings_.front(), phi, 1, out);
  } else if (upper == rings_.end()) {
    ring_weights(rings_.back(), phi, 1, out);
  } else {
    const Ring& lo = *(upper - 1);
    const float t = static_cast<float>((theta - lo.theta) / (upper->theta - lo.theta));
    ring_weights(lo, phi, 1 - t, out);
    ring_weights(*upper, phi, t, out);
  }
  return out;
}

}  // namespace spax
