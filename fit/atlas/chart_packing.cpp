#include "fit/atlas/chart_packing.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "spectral/error.hpp"

namespace spax {
namespace {

// A footprint by rows: the span of columns it occupies in each (conservative where a row's
// texels are not contiguous).
struct Rows {
  std::uint32_t width = 0, height = 0;
  std::vector<std::int32_t> first, end;  // per row; first == end: empty
};

Rows rows_of(const ChartFootprint& f) {
  Rows r;
  r.width = f.width, r.height = f.height;
  r.first.assign(f.height, std::numeric_limits<std::int32_t>::max()), r.end.assign(f.height, std::numeric_limits<std::int32_t>::min());
  for (std::uint32_t c = 0; c < f.width; ++c)
    for (std::int32_t y = f.bottom[c]; y < f.top[c]; ++y) {
      r.first[static_cast<std::size_t>(y)] = std::min(r.first[static_cast<std::size_t>(y)], static_cast<std::int32_t>(c));
      r.end[static_cast<std::size_t>(y)] = std::max(r.end[static_cast<std::size_t>(y)], static_cast<std::int32_t>(c) + 1);
    }
  for (std::uint32_t y = 0; y < f.height; ++y)
    if (r.first[y] >= r.end[y]) r.first[y] = r.end[y] = 0;
  return r;
}

// The atlas's free texels: per row, how many are free from each column rightward.
class FreeSpace {
public:
  explicit FreeSpace(std::uint32_t width) : width_(width) {}
  std::uint32_t height() const { return static_cast<std::uint32_t>(run_.size() / width_); }
  // The free run at (x, y); rows past the used ones are free.
  std::int32_t run(std::uint32_t x, std::uint32_t y) const {
    return y < height() ? run_[static_cast<std::size_t>(y) * width_ + x] : static_cast<std::int32_t>(width_ - x);
  }
  void occupy(std::uint32_t x0, std::uint32_t y, std::uint32_t x1) {
    while (height() <= y) {
      const std::size_t at = run_.size();
      run_.resize(at + width_);
      for (std::uint32_t x = 0; x < width_; ++x) run_[at + x] = static_cast<std::int32_t>(width_ - x);
    }
    std::int32_t* row = run_.data() + static_cast<std::size_t>(y) * width_;
    for (std::uint32_t x = x0; x < x1; ++x) row[x] = 0;
    for (std::uint32_t x = x0; x-- > 0 && row[x] > 0;) row[x] = row[x + 1] + 1;
  }

private:
  std::uint32_t width_;
  std::vector<std::int32_t> run_;
};

// The lowest, then leftmost, place for `r`; a failing row tells how far right the next try must
// move (its free run ends at an occupied texel the footprint would cover until it is past it).
std::pair<std::uint32_t, std::uint32_t> first_fit(const FreeSpace& space, const Rows& r, std::uint32_t width) {
  for (std::uint32_t y = 0;; ++y)
    for (std::uint32_t x = 0; x + r.width <= width;) {
      std::uint32_t skip = 0;
      for (std::uint32_t k = 0; k < r.height && !skip; ++k) {
        if (r.first[k] == r.end[k]) continue;
        const std::int32_t free = space.run(x + static_cast<std::uint32_t>(r.first[k]), y + k);
        if (free < r.end[k] - r.first[k]) skip = static_cast<std::uint32_t>(free) + 1;
      }
      if (!skip) return {x, y};
      x += skip;
    }
}

}  // namespace

AtlasPacking pack_charts(const std::vector<std::array<ChartFootprint, 4>>& footprints, std::uint32_t width) {
  AtlasPacking out;
  out.width = width;
  out.placements.resize(footprints.size());
  std::vector<std::size_t> order(footprints.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto size = [&](std::size_t c) { return std::uint64_t{footprints[c][0].width} * footprints[c][0].height; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size(a) > size(b); });
  FreeSpace space(width);
  for (std::size_t c : order) {
    std::uint32_t best_top = std::numeric_limits<std::uint32_t>::max();
    ChartPlacement best;
    Rows chosen;
    for (int k = 0; k < 4; ++k) {
      const ChartFootprint& f = footprints[c][static_cast<std::size_t>(k)];
      if (f.width > width) continue;
      const Rows r = rows_of(f);
      const auto [x, y] = first_fit(space, r, width);
      if (y + r.height < best_top) best_top = y + r.height, best = {x, y, k}, chosen = r;
    }
    if (best_top == std::numeric_limits<std::uint32_t>::max())
      throw InputError("atlas: chart " + std::to_string(c) + " is wider than the atlas (" + std::to_string(width) + " texels)");
    for (std::uint32_t k = 0; k < chosen.height; ++k)
      if (chosen.first[k] < chosen.end[k]) {
        space.occupy(best.x + static_cast<std::uint32_t>(chosen.first[k]), best.y + k, best.x + static_cast<std::uint32_t>(chosen.end[k]));
        out.height = std::max(out.height, best.y + k + 1);
      }
    out.placements[c] = best;
  }
  return out;
}

}  // namespace spax
