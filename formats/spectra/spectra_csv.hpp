// Spectra as CSV: '#' comment lines, a header row (wavelength column, then one name per
// spectrum), then one row per wavelength in nm, strictly increasing.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace spax {

// `source` names the file in messages. Throws InputError "source:line: problem".
SpectralTable parse_spectra_csv(std::string_view text, const std::string& source);
std::string format_spectra_csv(const SpectralTable& table);

}  // namespace spax
