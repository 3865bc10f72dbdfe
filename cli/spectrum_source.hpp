// Resolving what a user names on the command line to a spectrum: an illuminant name or a
// spectra file (FILE, or FILE#COLUMN when it holds several spectra).
#pragma once
#include <string>

#include "spectral/spectral_table.hpp"

namespace spax::cli {

SampledSpectrum illuminant_from_argument(const std::string& argument);
// A reflectance from a spectra file: FILE (holding one spectrum) or FILE#NAME.
SampledSpectrum reflectance_from_argument(const std::string& argument);

}  // namespace spax::cli
