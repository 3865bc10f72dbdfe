#include "spectral/wavelength_grid.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "spectral/error.hpp"

namespace spax {

WavelengthGrid WavelengthGrid::range(double start, double end, double step) {
  if (!(step > 0) || !std::isfinite(start) || !std::isfinite(end) || !(end >= start))
    throw InputError("wavelength grid " + format_number(start) + ":" + format_number(end) + ":" +
                     format_number(step) + ": needs start <= end and step > 0");
  const double intervals = (end - start) / step;
  const double rounded = std::round(intervals);
  if (std::abs(intervals - rounded) > 1e-6)
    throw InputError("wavelength grid: end " + format_number(end) + " nm is not on the grid from " +
                     format_number(start) + " nm in steps of " + format_number(step) + " nm");
  if (start <= 0) throw InputError("wavelength grid: start must be a positive wavelength in nm");
  return {start, step, static_cast<std::size_t>(rounded) + 1};
}

WavelengthGrid WavelengthGrid::parse(std::string_view text) {
  std::vector<double> parts;
  std::size_t pos = 0;
  while (parts.size() < 4) {
    const std::size_t colon = text.find(':', pos);
    const std::string_view piece = text.substr(pos, colon == std::string_view::npos ? colon : colon - pos);
    double value = 0;
    auto [ptr, ec] = std::from_chars(piece.data(), piece.data() + piece.size(), value);
    if (ec != std::errc() || ptr != piece.data() + piece.size() || piece.empty())
      throw InputError("wavelength grid '" + std::string(text) + "': expected START:END:STEP in nm, e.g. 380:780:5");
    parts.push_back(value);
    if (colon == std::string_view::npos) break;
    pos = colon + 1;
  }
  if (parts.size() != 3)
    throw InputError("wavelength grid '" + std::string(text) + "': expected START:END:STEP in nm, e.g. 380:780:5");
  return range(parts[0], parts[1], parts[2]);
}

std::string WavelengthGrid::to_string() const {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%g:%g:%g", start, end(), step);
  return buffer;
}

}  // namespace spax
