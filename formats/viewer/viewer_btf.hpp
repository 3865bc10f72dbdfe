// The BTF part of `spax view`'s material.js: the DFMF factors as tables the page's shader decodes
// per pixel (formats/viewer/viewer_page.cpp), cut to a component budget, and the ring sampling of its
// view and light directions as the renderer interpolates them (render/material/btf_sampling.hpp).
#pragma once
#include <cstddef>

#include "formats/base/json.hpp"
#include "render/material/btf_representation.hpp"

namespace spax {

struct BtfViewerTables {
  std::size_t components = 0;         // kept per channel
  std::size_t stored_components = 0;  // in the material
  double truncation_error = 0;        // truncated_decode_error of the cut
  std::size_t bytes_per_texel = 0;    // the page's float tables per texel (the factors SxV, the heightfield)
  std::size_t shared_bytes = 0;       // the tables every texel shares (U, the direction tables)
};

// Writes the value of material.js's "btf" member. max_components ≥ 1.
BtfViewerTables write_btf_viewer_tables(Json& j, const BtfDfmfRepresentation& rep, std::size_t max_components);

}  // namespace spax
