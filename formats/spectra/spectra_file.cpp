#include "formats/spectra/spectra_file.hpp"

#include <algorithm>
#include <cctype>

#include "formats/base/atomic_file.hpp"
#include "formats/spectra/cgats.hpp"
#include "formats/spectra/spectra_csv.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {
bool is_csv(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".csv";
}
}  // namespace

SpectralTable read_spectra(const std::filesystem::path& path, SpectraKind kind) {
  const std::string source = path.string();
  const std::string text = detail::read_text_file(path);
  SpectralTable table = is_csv(path) ? parse_spectra_csv(text, source) : spectra_from_cgats(parse_cgats(text, source), source);
  if (kind == SpectraKind::Emission) {
    for (std::size_t i = 0; i < table.size(); ++i)
      for (std::size_t k = 0; k < table.wavelengths.size(); ++k)
        if (table.columns[i][k] < 0)
          throw InputError(source + ": spectrum '" + table.names[i] + "' is negative (" + format_number(table.columns[i][k]) +
                           ") at " + format_number(table.wavelengths[k]) + " nm; an SPD cannot be negative");
  }
  return table;
}

void write_spectra(const std::filesystem::path& path, const SpectralTable& table, SpectraKind kind) {
  write_file_atomically(path, is_csv(path) ? format_spectra_csv(table)
                                           : format_spectra_cgats(table, path.stem().string(), kind == SpectraKind::Emission));
}

}  // namespace spax
