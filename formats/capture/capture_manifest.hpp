// manifest.xml of a capture folder: the device and every frame (render/device/capture.hpp). Reading
// checks the whole manifest and reports every problem found in one error, with line numbers.
#pragma once
#include <filesystem>
#include <string>

#include "render/device/capture.hpp"

namespace spax {

inline constexpr int kCaptureMajor = 1, kCaptureMinor = 2;

std::string capture_manifest_xml(const Capture& capture);
// `source` names the file in messages. Throws InputError listing every problem.
Capture parse_capture_manifest(const std::string& text, const std::string& source);

void write_capture_manifest(const std::filesystem::path& path, const Capture& capture);
Capture read_capture_manifest(const std::filesystem::path& path);

// A capture named by its folder (its manifest.xml) or by a manifest file (e.g. a calibrated one).
std::filesystem::path manifest_path(const std::filesystem::path& capture);
// Where a manifest's frames are: its folder, or the folder its `frames` attribute names.
std::filesystem::path frames_folder(const std::filesystem::path& manifest, const Capture& capture);

}  // namespace spax
