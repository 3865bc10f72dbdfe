// A Bonn BTF file's contents as a spax Material (a `btf-dfmf` representation), and back.
// spax writes what Bonn's header cannot hold (the wavelength grid, each channel's spectrum, the
// heightfield) in the header's XML as <spax_btf>, so .spax → .btf → .spax keeps them. Files from
// elsewhere get a flat heightfield at the file's ppmm and a basis from their channels: numeric
// names are wavelengths (hat functions); R, G, B become the smoothest spectra with exactly those
// sRGB (D65) primaries.
#pragma once
#include <string>

#include "render/material/btf_dfmf.hpp"
#include "render/material/material.hpp"

namespace spax {

Material material_from_bonn(DfmfBtf btf, const std::string& source);
// InputError if the material's primary representation is not a BTF.
DfmfBtf bonn_from_material(const Material& material, const std::string& target);

}  // namespace spax
