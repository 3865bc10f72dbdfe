// Calibrated frames' pixels spilled to a scratch file as each frame is calibrated, and read back
// one frame at a time as the sample store's tiles are built (the seed's "data reordering"): a
// scan's memory then follows its tile, not its capture. The file is unlinked as soon as it is
// made, so nothing is left behind, not even by a killed process; its space is freed on close.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace spax {

class FrameSpill {
public:
  // A scratch file in `folder` (InputError if it cannot be made there).
  explicit FrameSpill(const std::filesystem::path& folder);
  ~FrameSpill();
  FrameSpill(const FrameSpill&) = delete;
  FrameSpill& operator=(const FrameSpill&) = delete;

  // Appends one frame's pixels; returns where they start. Not thread-safe (calibration is serial).
  std::uint64_t write(const std::vector<float>& value, const std::vector<float>& variance, const std::vector<std::uint8_t>& flags);
  // Reads `pixels` pixels back from `at`, value times `scale` and variance times scale² (as
  // calibrate_capture scales frames held in memory, in the same float operations). Thread-safe.
  void read(std::uint64_t at, std::size_t pixels, float scale, std::vector<float>& value, std::vector<float>& variance, std::vector<std::uint8_t>& flags) const;
  std::uint64_t bytes() const { return end_; }

private:
  int fd_ = -1;
  std::uint64_t end_ = 0;
  std::string folder_;
};

}  // namespace spax
