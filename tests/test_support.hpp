// Helpers shared by the unit tests: paths into the source tree, temporary folders.
#pragma once
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "fit/share/rank_share.hpp"

namespace spax {
class SvbrdfWard;
struct RenderResult;
}

namespace spax::test {

// A file of the project's own source tree (e.g. "data/cie_tcs_5nm.csv").
std::filesystem::path source_path(const std::string& relative);

// A fresh empty folder, removed when the object goes out of scope.
class TempDir {
public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& path, const std::string& text);

// The largest |a − b| / |b| over the pixels where the reference b is lit (|XYZ| ≥ 1e-6), and
// how many those are: a render against its reference (the fast path against band integration).
std::pair<double, std::size_t> worst_relative_difference(const RenderResult& a, const RenderResult& reference);

// CHECKs that two SVBRDFs hold the same maps, grid and model, bit for bit.
void check_same_svbrdf(const SvbrdfWard& a, const SvbrdfWard& b);
std::string read_text(const std::filesystem::path& path);

// Threads standing in for the ranks of an MPI job: an all-gather that waits for all of them.
class ThreadRanks {
public:
  explicit ThreadRanks(std::size_t n) : n_(n), slots_(n) {}
  std::vector<std::string> all_gather(std::size_t rank, const std::string& mine) {
    std::unique_lock lock(mutex_);
    const std::size_t round = round_;
    slots_[rank] = mine;
    if (++arrived_ == n_) {
      result_ = slots_, arrived_ = 0, ++round_;
      done_.notify_all();
    } else {
      done_.wait(lock, [&] { return round_ != round; });
    }
    return result_;  // not overwritten before every rank has left: the next round needs them all
  }
  RankShare share(std::size_t rank) {
    return {rank, n_, [this, rank](const std::string& mine) { return all_gather(rank, mine); }};
  }

private:
  std::size_t n_, arrived_ = 0, round_ = 0;
  std::vector<std::string> slots_, result_;
  std::mutex mutex_;
  std::condition_variable done_;
};

}  // namespace spax::test
