// Bonn University's BTF files (UBO2014), DFMF flavour `!DFMF08FCR` (REFERENCE.md §6): written
// as version 4 (channel names; numeric names are wavelengths), factors as half or single floats;
// read with every size checked against the file.
#pragma once
#include <filesystem>

#include "render/btf_dfmf.hpp"

namespace spax {

// Atomic: nothing appears at `path` unless all of it is written.
void write_bonn_dfmf(const std::filesystem::path& path, const DfmfBtf& btf, bool half = true);

// InputError naming the file, the byte offset and the problem for another signature, a
// truncated or inconsistent header, sizes that disagree, or factors that are not finite.
DfmfBtf read_bonn_btf(const std::filesystem::path& path);

}  // namespace spax
