// Reading and writing spectra files by extension: .csv, or CGATS (.sp .ti3 .cie .ti1 .ti2
// .cgats .txt). The one entry point the CLI uses for "any SPD or reflectance from a file".
#pragma once
#include <filesystem>

#include "spectral/spectral_table.hpp"

namespace spax {

enum class SpectraKind { Reflectance, Emission };

// Emission files must not have negative values (an SPD cannot emit negative power);
// reflectances may dip below zero by instrument noise and are kept as measured.
SpectralTable read_spectra(const std::filesystem::path& path, SpectraKind kind = SpectraKind::Reflectance);

// Writes atomically; the format follows the extension (.csv, else CGATS).
void write_spectra(const std::filesystem::path& path, const SpectralTable& table,
                   SpectraKind kind = SpectraKind::Reflectance);

}  // namespace spax
