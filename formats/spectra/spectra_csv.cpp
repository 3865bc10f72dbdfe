#include "formats/spectra/spectra_csv.hpp"

#include <cstdio>

#include "formats/base/numeric_csv.hpp"
#include "spectral/error.hpp"

namespace spax {

SpectralTable parse_spectra_csv(std::string_view text, const std::string& source) {
  const NumericTable numeric = parse_numeric_csv(text, source, 2);
  SpectralTable table;
  table.names.assign(numeric.names.begin() + 1, numeric.names.end());
  table.columns.resize(table.names.size());
  for (std::size_t r = 0; r < numeric.rows.size(); ++r) {
    const std::vector<double>& row = numeric.rows[r];
    if (!(row[0] > 0))
      throw input_error_at(source, numeric.row_lines[r], "wavelength " + format_number(row[0]) + " nm is not positive");
    if (!table.wavelengths.empty() && !(row[0] > table.wavelengths.back()))
      throw input_error_at(source, numeric.row_lines[r], "wavelength " + format_number(row[0]) +
                                                             " nm does not increase (previous row " +
                                                             format_number(table.wavelengths.back()) + " nm)");
    table.wavelengths.push_back(row[0]);
    for (std::size_t i = 1; i < row.size(); ++i) table.columns[i - 1].push_back(row[i]);
  }
  return table;
}

std::string format_spectra_csv(const SpectralTable& table) {
  std::string out = "wavelength_nm";
  for (const auto& name : table.names) out += "," + name;
  out += "\n";
  char buffer[32];
  for (std::size_t k = 0; k < table.wavelengths.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.10g", table.wavelengths[k]);
    out += buffer;
    for (const auto& column : table.columns) {
      std::snprintf(buffer, sizeof buffer, ",%.10g", column[k]);
      out += buffer;
    }
    out += "\n";
  }
  return out;
}

}  // namespace spax
