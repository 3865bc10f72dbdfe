#include "cli/spectrum_source.hpp"

#include <filesystem>
#include <optional>

#include "formats/spectra/spectra_file.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax::cli {

namespace {

// FILE or FILE#COLUMN split; nothing when FILE is not a file.
std::optional<std::pair<std::string, std::string>> file_and_column(const std::string& argument) {
  std::string path = argument, column;
  if (const auto hash = argument.rfind('#'); hash != std::string::npos) {
    path = argument.substr(0, hash);
    column = argument.substr(hash + 1);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  return std::pair{path, column};
}

SampledSpectrum one_spectrum(const std::string& path, const std::string& column, SpectraKind kind) {
  const SpectralTable table = read_spectra(path, kind);
  if (!column.empty()) return table.spectrum(column);
  if (table.size() != 1)
    throw InputError(path + ": holds " + std::to_string(table.size()) + " spectra; choose one as " + path + "#NAME");
  return table.spectrum(0);
}

}  // namespace

SampledSpectrum illuminant_from_argument(const std::string& argument) {
  const auto file = file_and_column(argument);
  if (!file) return illuminant_by_name(argument);
  return one_spectrum(file->first, file->second, SpectraKind::Emission);
}

SampledSpectrum reflectance_from_argument(const std::string& argument) {
  const auto file = file_and_column(argument);
  if (!file) throw InputError(argument + ": no such spectra file (give FILE or FILE#NAME)");
  return one_spectrum(file->first, file->second, SpectraKind::Reflectance);
}

}  // namespace spax::cli
