// Capture frames: 16-bit monochrome images stored as multi-page TIFF, one file per camera and
// turntable step (every light, filter, exposure and pattern of one view together: one file to
// open per view, a few hundred pages, deflate with horizontal differencing, lossless). libtiff
// rather than OpenImageIO: Debian's OpenImageIO costs every command 0.35 s of start-up.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/device/capture.hpp"

namespace spax {

struct Frame16 {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint16_t> pixels;  // row-major, row 0 at the top
};

// Writes all pages atomically.
void write_frame_stack(const std::filesystem::path& path, const std::vector<Frame16>& pages);

// Number of pages; InputError if the file is not a readable TIFF.
std::size_t frame_stack_pages(const std::filesystem::path& path);

// One page; InputError naming the file and page if it is missing or not 16-bit single-channel.
Frame16 read_frame(const std::filesystem::path& path, std::size_t page);

// Frame `index` of a capture in `folder`: its pixels, checked against its camera's size
// (InputError naming the file, page and sizes otherwise).
std::vector<std::uint16_t> read_capture_frame(const std::filesystem::path& folder, const Capture& capture, std::size_t index);

}  // namespace spax
