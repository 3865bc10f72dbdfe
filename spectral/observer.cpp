#include "spectral/observer.hpp"

#include <string>

#include "spectral/embedded_data.hpp"
#include "spectral/error.hpp"

namespace spax {

static Observer load_observer(const char* name, const char* file) {
  const SpectralTable& table = detail::embedded_table(file);
  const WavelengthGrid grid = WavelengthGrid::range(table.wavelengths.front(), table.wavelengths.back(), 1.0);
  return {name, Spectrum(grid, table.columns[0]), Spectrum(grid, table.columns[1]), Spectrum(grid, table.columns[2])};
}

const Observer& Observer::cie1931() {
  static const Observer observer = load_observer("1931", "cie1931_2deg_xyz_cmf_1nm.csv");
  return observer;
}

const Observer& Observer::cie1964() {
  static const Observer observer = load_observer("1964", "cie1964_10deg_xyz_cmf_1nm.csv");
  return observer;
}

const Observer& Observer::by_name(std::string_view name) {
  std::string n(name);
  for (const char* suffix : {"deg", "°"})
    if (n.size() > std::string(suffix).size() && n.ends_with(suffix)) n.resize(n.size() - std::string(suffix).size());
  if (n == "1931" || n == "2") return cie1931();
  if (n == "1964" || n == "10") return cie1964();
  throw InputError("unknown observer '" + std::string(name) + "' (use 1931 for the 2° or 1964 for the 10° observer)");
}

}  // namespace spax
