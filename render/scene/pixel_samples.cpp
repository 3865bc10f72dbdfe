#include "render/scene/pixel_samples.hpp"

#include <cstdint>

namespace spax {
namespace {

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a well-mixed 64-bit hash.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

}  // namespace

std::pair<double, double> pixel_sample(std::size_t px, std::size_t py, unsigned s, unsigned n) {
  if (n <= 1) return {0.5, 0.5};
  unsigned rows = 1;
  for (unsigned r = 1; r * r <= n; ++r)
    if (n % r == 0) rows = r;
  const unsigned columns = n / rows;
  const std::uint64_t h = mix((static_cast<std::uint64_t>(py) << 40) ^ (static_cast<std::uint64_t>(px) << 16) ^ s);
  const double jx = unit(h), jy = unit(mix(h ^ 0x9e3779b97f4a7c15ull));
  return {(static_cast<double>(s % columns) + jx) / columns, (static_cast<double>(s / columns) + jy) / rows};
}

}  // namespace spax
