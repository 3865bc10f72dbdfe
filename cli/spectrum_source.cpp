#include "cli/spectrum_source.hpp"

#include <filesystem>

#include "formats/spectra/spectra_file.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax::cli {

SampledSpectrum illuminant_from_argument(const std::string& argument) {
  std::string path = argument, column;
  if (const auto hash = argument.rfind('#'); hash != std::string::npos) {
    path = argument.substr(0, hash);
    column = argument.substr(hash + 1);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return illuminant_by_name(argument);
  const SpectralTable table = read_spectra(path, SpectraKind::Emission);
  if (!column.empty()) return table.spectrum(column);
  if (table.size() != 1)
    throw InputError(path + ": holds " + std::to_string(table.size()) + " spectra; choose one as " + path + "#NAME");
  return table.spectrum(0);
}

}  // namespace spax::cli
