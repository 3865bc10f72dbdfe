// Finished tiles of `spax scan`'s fit in a folder beside the output (OUT.spax.fit-tiles/), so an
// interrupted scan restarts from them. Each tile file carries a key of the capture and the fit
// options; a file with another key, or damaged, is ignored and its tile fitted again.
#pragma once
#include <filesystem>
#include <set>
#include <string>

#include "fit/svbrdf/svbrdf_fit.hpp"

namespace spax::cli {

class FitCheckpointFolder {
public:
  FitCheckpointFolder(std::filesystem::path folder, std::string key);
  FitCheckpoint callbacks();
  // Whether a tile file with this key is there (its header read, not the tile).
  bool saved(std::size_t tile) const;
  // Takes the tile for this run (`run`: the same word on every rank of one job) by creating its
  // claim file exclusively (O_EXCL, which local filesystems, NFS v3 and later and the cluster
  // filesystems honour): true for exactly one rank of the job. Other runs' claims are ignored.
  bool claim(std::size_t tile, const std::string& run);
  std::size_t claims(const std::string& run) const;  // the tiles that run claimed
  void remove();  // after the output is written
  std::size_t loaded() const { return loaded_; }
  std::size_t mismatched() const { return mismatched_.size(); }  // tile files there of another key, or damaged

private:
  std::filesystem::path file_of(std::size_t tile) const;
  // Whether `bytes` start with the magic and this key; `pos` then points past them.
  bool has_key(const std::string& bytes, std::size_t& pos) const;
  std::filesystem::path folder_;
  std::string key_;
  std::size_t loaded_ = 0;
  std::set<std::size_t> mismatched_;
};

}  // namespace spax::cli
