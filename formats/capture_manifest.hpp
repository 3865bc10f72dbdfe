// manifest.xml of a capture folder: the device and every frame (render/capture.hpp). Reading
// checks the whole manifest and reports every problem found in one error, with line numbers.
#pragma once
#include <filesystem>
#include <string>

#include "render/capture.hpp"

namespace spax {

inline constexpr int kCaptureMajor = 1, kCaptureMinor = 0;

std::string capture_manifest_xml(const Capture& capture);
// `source` names the file in messages. Throws InputError listing every problem.
Capture parse_capture_manifest(const std::string& text, const std::string& source);

void write_capture_manifest(const std::filesystem::path& path, const Capture& capture);
Capture read_capture_manifest(const std::filesystem::path& path);

}  // namespace spax
