// Bonn University's BTF files (UBO2014), REFERENCE.md §6: DFMF (`!DFMF08FCR`) written as version
// 4 (channel names; numeric names are wavelengths; the cosine flag and XML as the BTF has them),
// factors as half or single floats; DFMF and FMF (`!FMF12FCER`) read with every size checked
// against the file. An FMF's single factorisation becomes one DFMF channel per colour channel
// (sharing SxV), so it decodes exactly.
#pragma once
#include <filesystem>

#include "render/material/btf_dfmf.hpp"

namespace spax {

// Atomic: nothing appears at `path` unless all of it is written.
void write_bonn_dfmf(const std::filesystem::path& path, const DfmfBtf& btf, bool half = true);

// InputError naming the file, the byte offset and the problem for another signature, a
// truncated or inconsistent header, sizes that disagree, or factors that are not finite.
DfmfBtf read_bonn_btf(const std::filesystem::path& path);

}  // namespace spax
