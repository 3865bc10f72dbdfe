// Charts packed into one image: each chart, largest first, goes to the lowest place (then the
// leftmost) where its texels, gutter included, meet no chart placed before, in whichever of its
// four orientations (turned by quarters) ends lowest — a first fit over the atlas's free texels,
// as xatlas packs, rather than Lévy et al.'s (2002) horizon ("Tetris") packing, which leaves the
// space under every overhang empty.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace spax {

// The texels a chart occupies, column by column from its box's left: rows bottom[c] up to (not
// including) top[c], counted from the box's bottom; bottom == top for a column it does not use.
struct ChartFootprint {
  std::uint32_t width = 0, height = 0;
  std::vector<std::int32_t> bottom, top;
};

struct ChartPlacement {
  std::uint32_t x = 0, y = 0;  // where the box's lower-left texel lands
  int quarters = 0;            // the footprint used: the chart turned this many quarters
};

struct AtlasPacking {
  std::vector<ChartPlacement> placements;  // per chart
  std::uint32_t width = 0, height = 0;
};

// `footprints[c][k]`: chart c turned k quarters counter-clockwise. `width` is the atlas's (at
// least the narrower side of every chart); the height is what the packing needs.
AtlasPacking pack_charts(const std::vector<std::array<ChartFootprint, 4>>& footprints, std::uint32_t width);

}  // namespace spax
