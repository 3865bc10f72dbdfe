// Materials in .spax files: what the manifest says about a Material (units, grid, heightfield,
// representations, regions, colour data, provenance) and which maps hold its arrays.
#pragma once
#include <filesystem>
#include <string>

#include "render/material/material.hpp"

namespace spax {

struct SpaxWriteOptions {
  int level = 9;           // Zstandard level, 1..19
  bool half = false;       // appearance maps as f16 (height stays f32, regions u16)
  std::uint32_t tile = 256;
};

// Atomic and deterministic: the same material and options give the same bytes.
void write_spax(const std::filesystem::path& path, const Material& material, const SpaxWriteOptions& options = {});

// Reads and validates a whole material; InputError naming the file and the problem.
Material read_spax(const std::filesystem::path& path);

// The manifest of a material whose maps have been written (used by write_spax and tests).
std::string spax_version_string();

}  // namespace spax
