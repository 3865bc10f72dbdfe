// Building hostile or newer .spax files for tests and fuzzing: swap the manifest of a valid
// file and fix its checksums, as a newer writer (or an attacker) would.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace spax::test {

std::string manifest_of(const std::vector<std::uint8_t>& file);
std::vector<std::uint8_t> with_manifest(const std::vector<std::uint8_t>& file, const std::string& manifest, std::uint16_t major,
                                        std::uint16_t minor);

}  // namespace spax::test
