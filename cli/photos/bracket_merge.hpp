// Exposure brackets of a camera merged into one linear HDR image, as `spax hdr merge` and
// `spax fit-images` (a bracket per light) do it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "formats/material/spectral_exr.hpp"
#include "spectral/camera/camera_response.hpp"

namespace spax::cli {

struct BracketMerge {
  ChannelImage image;                  // Y, or R G B: exposure per unit time
  std::vector<CameraResponse> curves;  // per channel
  std::vector<std::string> files;      // in increasing exposure
  std::vector<double> times;           // seconds, the same order
  std::string method;                  // "linear" or "debevec"
  std::string time_source;             // "--exposure-times" or what the metadata gave
  bool raw = false;                    // camera raw: linear camera RGB
  std::size_t unusable = 0;            // the largest count over channels of pixels clipped or black in every exposure
};

// `given` in any order of exposure; `times` in seconds, one per file, or from each file's EXIF
// (aperture and ISO differences folded in); `method` "linear", "debevec" or empty (linear for
// raw and 16-bit images, debevec for 8-bit ones). InputError naming the file for a file given
// twice, floating-point files, sizes that differ, missing or non-positive exposure times, and a
// channel clipped or black everywhere.
BracketMerge merge_bracket(const std::vector<std::string>& given, const std::optional<std::vector<double>>& times, std::string method);

}  // namespace spax::cli
