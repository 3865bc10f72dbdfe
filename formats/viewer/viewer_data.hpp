// How `spax view` hands numbers to its page: float32 arrays as base64 (little-endian, as a
// Float32Array reads them), and RGBA float textures, per texel or as flat tables of vec4.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "formats/base/json.hpp"

namespace spax {

std::string base64_floats(const std::vector<float>& values);

// RGBA floats per texel (texel order, row 0 = y 0, as WebGL uploads them).
std::vector<float> rgba_per_texel(std::size_t texels, const std::function<void(std::size_t, float*)>& fill);

// A table of vec4 the shader reads by index (texelFetch at (i % width, i / width)): `values`
// holds 4 floats per entry. Written as {"width", "entries", "data"}, padded to whole rows.
constexpr std::size_t kViewerTableWidth = 4096;  // WebGL 2 guarantees 2048; every browser has 4096 or more
void write_vec4_table(Json& j, std::vector<float> values);
// The bytes a table of `entries` vec4 takes in the page's memory.
std::size_t vec4_table_bytes(std::size_t entries);

}  // namespace spax
