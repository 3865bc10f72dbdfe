// Atomic file output: write to a temporary file beside the target, fsync, then rename, so a
// failure never leaves a partial file under the target's name.
#pragma once
#include <filesystem>
#include <string_view>

namespace spax {

// Replaces `path` with `content` atomically; throws InputError naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace spax
