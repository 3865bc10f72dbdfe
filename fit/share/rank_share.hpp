// The ranks of one job sharing a scan's work (MPI under `mpirun -n N spax scan`, docs/cluster.md),
// as the pipeline sees them: a stage's items (views, tiles) are each computed by one rank, and
// then every rank has all of them, taken in item order, so what follows is the same for any
// rank count. The pipeline knows no MPI: cli/ranks gives it the all-gather.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace spax {

struct RankShare {
  std::size_t rank = 0, size = 1;
  // Collective: every rank's bytes (any length each), by rank. Unset for one rank.
  std::function<std::vector<std::string>(const std::string&)> all_gather;
};

// compute(i) on the rank that owns item i (i mod size = rank), then take(i, its bytes) on every
// rank for every i in [0, count) in order. One rank: compute and take item by item, nothing
// held. Shared: one all-gather of everything, or, with `per_round`, one per round of
// per_round · size items, so only a round's bytes are held (large items: the BTF's group sums).
// Collective: every rank must call it with the same count and per_round.
void share_items(const RankShare& share, std::size_t count, const std::function<std::string(std::size_t)>& compute,
                 const std::function<void(std::size_t, const std::string&)>& take, std::size_t per_round = SIZE_MAX);

}  // namespace spax
