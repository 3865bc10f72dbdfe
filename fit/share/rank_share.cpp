#include "fit/share/rank_share.hpp"

#include <algorithm>
#include <stdexcept>

#include "spectral/bytes.hpp"

namespace spax {

void share_items(const RankShare& share, std::size_t count, const std::function<std::string(std::size_t)>& compute,
                 const std::function<void(std::size_t, const std::string&)>& take, std::size_t per_round) {
  if (share.size <= 1) {
    for (std::size_t i = 0; i < count; ++i) take(i, compute(i));
    return;
  }
  if (!share.all_gather || share.rank >= share.size) throw std::logic_error("share_items: a rank share without its all-gather");
  // Rounds of up to per_round items a rank (the same rounds on every rank: they follow count).
  const std::size_t step = per_round >= count ? count : std::max<std::size_t>(per_round, 1) * share.size;
  for (std::size_t begin = 0; begin < count; begin += step) {
    const std::size_t end = std::min(count, begin + step);
    // This rank's items of the round, each as its length and bytes, in item order.
    std::string mine;
    for (std::size_t i = begin + share.rank; i < end; i += share.size) {
      const std::string bytes = compute(i);
      put(mine, static_cast<std::uint64_t>(bytes.size()));
      mine += bytes;
    }
    const std::vector<std::string> all = share.all_gather(mine);
    if (all.size() != share.size) throw std::logic_error("share_items: the all-gather gave another rank count");
    std::vector<std::size_t> at(share.size, 0);  // where each rank's next item starts
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t from_rank = (i - begin) % share.size;
      const std::string& from = all[from_rank];
      std::size_t& pos = at[from_rank];
      std::uint64_t size = 0;
      if (!get(from, pos, size) || size > from.size() - pos) throw std::logic_error("share_items: rank " + std::to_string(from_rank) + " sent short");
      take(i, from.substr(pos, size));
      pos += size;
    }
  }
}

}  // namespace spax
