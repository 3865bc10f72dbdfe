#include "fit/rank_share.hpp"

#include <stdexcept>

#include "spectral/bytes.hpp"

namespace spax {

void share_items(const RankShare& share, std::size_t count, const std::function<std::string(std::size_t)>& compute,
                 const std::function<void(std::size_t, const std::string&)>& take) {
  if (share.size <= 1) {
    for (std::size_t i = 0; i < count; ++i) take(i, compute(i));
    return;
  }
  if (!share.all_gather || share.rank >= share.size) throw std::logic_error("share_items: a rank share without its all-gather");
  // This rank's items, each as its length and bytes, in item order.
  std::string mine;
  for (std::size_t i = share.rank; i < count; i += share.size) {
    const std::string bytes = compute(i);
    put(mine, static_cast<std::uint64_t>(bytes.size()));
    mine += bytes;
  }
  const std::vector<std::string> all = share.all_gather(mine);
  if (all.size() != share.size) throw std::logic_error("share_items: the all-gather gave another rank count");
  std::vector<std::size_t> at(share.size, 0);  // where each rank's next item starts
  for (std::size_t i = 0; i < count; ++i) {
    const std::string& from = all[i % share.size];
    std::size_t& pos = at[i % share.size];
    std::uint64_t size = 0;
    if (!get(from, pos, size) || size > from.size() - pos) throw std::logic_error("share_items: rank " + std::to_string(i % share.size) + " sent short");
    take(i, from.substr(pos, size));
    pos += size;
  }
}

}  // namespace spax
