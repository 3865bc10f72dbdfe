// False-colour maps of a scalar per pixel (ΔE00) with a legend bar and labelled ticks, drawn
// with a built-in 3×5 pixel font so no font library is needed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace spax {

struct FalseColourImage {
  std::size_t width, height;
  std::vector<std::uint8_t> rgb;  // row 0 at the top
};

// values[i] for pixels where valid[i]; others grey. The scale runs 0..max_value (clipped
// above), the legend below the map is labelled with `label` and ticks every `tick` units.
FalseColourImage false_colour_map(std::size_t width, std::size_t height, const std::vector<float>& values,
                                  const std::vector<bool>& valid, double max_value, double tick, const std::string& label);

// The colour of t in [0, 1] on the map (dark blue → cyan → green → yellow → dark red).
void false_colour(double t, std::uint8_t rgb[3]);

}  // namespace spax
