// `spax view`: a self-contained static page (index.html, viewer.js, material.js, three.min.js)
// that relights a material spectrally in the browser: Lambert + Ward, dichromatic Blinn-Phong, or
// a DFMF BTF decoded per pixel. material.js carries, for each illuminant, the renderer's exact XYZ
// triples of the material's basis spectra (spectral, and the RGB pipeline's), so switching the
// light's SPD is exact spectral relighting; the page's shader is the renderer's.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "render/material/material.hpp"

namespace spax {

struct ViewerOptions {
  std::vector<std::string> illuminants = {"D65", "A", "FL4", "HP1", "LED-B3"};
  std::size_t btf_components = 16;  // per channel: the BTF's later (smaller) components are cut
  std::filesystem::path three_js;  // three.min.js (r160, the classic build: pages opened from disk cannot import modules)
};

struct ViewerSummary {
  std::size_t page_bytes = 0;       // the four files
  std::size_t bytes_per_texel = 0;  // float tables the page holds per texel
  std::size_t shared_bytes = 0;     // and for all texels together (a BTF's U and direction tables)
  std::size_t btf_components = 0, btf_stored_components = 0;  // kept, and in the material (0: not a BTF)
  double btf_truncation_error = 0;  // truncated_decode_error of the cut
};

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
ViewerSummary write_viewer(const std::filesystem::path& dir, const Material& material, const ViewerOptions& options);

}  // namespace spax
