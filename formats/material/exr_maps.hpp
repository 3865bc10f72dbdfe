// A material as a folder of EXR maps plus a small XML describing them (material.xml): kd and
// ks as spectral EXR with RGB previews, αx/αy, φ, F0, normal, height in mm, region indices.
#pragma once
#include <filesystem>

#include "formats/material/spectral_exr.hpp"
#include "render/material/material.hpp"

namespace spax {

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
void export_exr_maps(const std::filesystem::path& dir, const Material& material, bool half = false,
                     ExrCompression compression = ExrCompression::Zip);
Material import_exr_maps(const std::filesystem::path& dir);

}  // namespace spax
