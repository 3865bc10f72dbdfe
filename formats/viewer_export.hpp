// `spax view`: a self-contained static page (index.html, viewer.js, material.js, three.min.js)
// that relights a Lambert + Ward SVBRDF spectrally in the browser. material.js carries, for each
// illuminant, the renderer's exact per-texel XYZ triples (spectral, and the RGB pipeline's), so
// switching the light's SPD is exact spectral relighting; the page's shader is the renderer's.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "render/material.hpp"

namespace spax {

struct ViewerOptions {
  std::vector<std::string> illuminants = {"D65", "A", "FL4", "HP1", "LED-B3"};
  std::filesystem::path three_js;  // three.min.js (r160, the classic build: pages opened from disk cannot import modules)
};

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
void write_viewer(const std::filesystem::path& dir, const Material& material, const ViewerOptions& options);

}  // namespace spax
