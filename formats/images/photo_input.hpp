// Users' photographs in any format: PNG through libpng (fast, no metadata read), everything else
// (JPEG, TIFF, camera raw and DNG, …) through OpenImageIO in a plugin opened on first use
// (photo_plugin.h says why), with the exposure metadata the file carries.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "formats/images/image_input.hpp"

namespace spax {

struct Photo {
  StoredImage image;             // integer files (image.bits 8 or 16)
  std::vector<float> floating;   // floating-point files (EXR, HDR, float TIFF), as stored: image.bits 32, image.values empty
  std::optional<double> exposure_s, f_number, iso;  // EXIF ExposureTime, FNumber, ISO where present
  bool raw = false;                                 // camera raw: linear camera RGB
  std::string format;                               // "png", "jpeg", "tiff", "raw", …
};

// InputError naming the file for anything unreadable: truncated or damaged files, unknown raw
// cameras, images that are neither grey nor RGB, a missing plugin.
Photo read_photo(const std::filesystem::path& path);

}  // namespace spax
