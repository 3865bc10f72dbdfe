#include "spectral/illuminant.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <utility>

#include "spectral/embedded_data.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

struct TableColumn {
  const char* name;
  const char* file;
  const char* column;
};

std::vector<TableColumn> tabulated_illuminants() {
  std::vector<TableColumn> list = {{"A", "cie_illuminant_A_5nm.csv", "A"},
                                   {"D50", "cie_illuminant_D50_5nm.csv", "D50"},
                                   {"D65", "cie_illuminant_D65_5nm.csv", "D65"},
                                   {"ID50", "cie_illuminants_ID65_ID50_5nm.csv", "ID50"},
                                   {"ID65", "cie_illuminants_ID65_ID50_5nm.csv", "ID65"}};
  for (const char* file : {"cie_illuminants_F1-F12_5nm.csv", "cie_illuminants_FL3.1-FL3.15_5nm.csv",
                           "cie_illuminants_HP1-HP5_5nm.csv", "cie_illuminants_LED_5nm.csv"}) {
    // The names live in the cached table, which lives as long as the program.
    for (const std::string& column : detail::embedded_table(file).names) list.push_back({column.c_str(), file, column.c_str()});
  }
  return list;
}

const std::vector<TableColumn>& tabulated() {
  static const std::vector<TableColumn> list = tabulated_illuminants();
  return list;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "D6500K" → 6500 for prefix "D"; nullopt-like NaN when the name is not of that form.
double kelvin_suffix(const std::string& name, const std::string& prefix) {
  if (name.size() < prefix.size() + 2 || !name.starts_with(prefix) || name.back() != 'K') return NAN;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size() - 1;
  double value = 0;
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last) return NAN;
  return value;
}

SampledSpectrum named(SampledSpectrum s, std::string name) {
  s.name = std::move(name);
  return s;
}

}  // namespace

std::vector<std::string> illuminant_names() {
  std::vector<std::string> names = {"A", "D50", "D55", "D65", "D75", "E"};
  for (const auto& t : tabulated())
    if (std::find(names.begin(), names.end(), t.name) == names.end()) names.emplace_back(t.name);
  return names;
}

Eigen::Vector2d daylight_chromaticity(double cct) {
  if (!(cct >= 4000 && cct <= 25000))
    throw InputError("daylight CCT " + format_number(cct) + " K is out of the CIE D-series range 4000..25000 K");
  const double t = cct, t2 = t * t, t3 = t2 * t;
  const double x = cct <= 7000 ? -4.6070e9 / t3 + 2.9678e6 / t2 + 0.09911e3 / t + 0.244063
                               : -2.0064e9 / t3 + 1.9018e6 / t2 + 0.24748e3 / t + 0.237040;
  return {x, -3.0 * x * x + 2.870 * x - 0.275};
}

SampledSpectrum daylight_illuminant(double cct) {
  const Eigen::Vector2d xy = daylight_chromaticity(cct);
  const double m = 0.0241 + 0.2562 * xy.x() - 0.7341 * xy.y();
  const double m1 = std::round(1000.0 * (-1.3515 - 1.7703 * xy.x() + 5.9114 * xy.y()) / m) / 1000.0;
  const double m2 = std::round(1000.0 * (0.0300 - 31.4424 * xy.x() + 30.0717 * xy.y()) / m) / 1000.0;
  const SpectralTable& basis = detail::embedded_table("cie_daylight_basis_S0_S1_S2_5nm.csv");
  SampledSpectrum out{std::string("D").append(std::to_string(std::lround(cct))).append("K"), basis.wavelengths, {}};
  out.values.resize(basis.wavelengths.size());
  for (std::size_t k = 0; k < out.values.size(); ++k)
    out.values[k] = basis.columns[0][k] + m1 * basis.columns[1][k] + m2 * basis.columns[2][k];
  return out;
}

double planck_radiance(double wavelength_nm, double temperature) {
  constexpr double c1 = 3.741771852e-16;  // 2πhc², W·m²; radiance is c1/π
  constexpr double c2 = 1.4388e-2;        // m·K, the value CIE 015:2018 uses for illuminant A
  const double lambda = wavelength_nm * 1e-9;
  const double exitance = c1 / std::pow(lambda, 5) / std::expm1(c2 / (lambda * temperature));
  return exitance / M_PI * 1e-9;  // per nm, per steradian
}

SampledSpectrum blackbody(double temperature) {
  if (!(temperature >= 100 && temperature <= 1e6))
    throw InputError("blackbody temperature " + format_number(temperature) + " K is outside 100..1e6 K");
  SampledSpectrum out{std::string("BB").append(std::to_string(std::lround(temperature))).append("K"), {}, {}};
  const double at560 = planck_radiance(560.0, temperature);
  for (int nm = 300; nm <= 1000; ++nm) {
    out.wavelengths.push_back(nm);
    out.values.push_back(100.0 * planck_radiance(nm, temperature) / at560);
  }
  return out;
}

SampledSpectrum illuminant_by_name(std::string_view requested) {
  const std::string name = upper(requested);
  if (name == "E") return {"E", {300.0, 830.0}, {100.0, 100.0}};
  if (name == "D55") return named(daylight_illuminant(5500.0 * 1.4388 / 1.4380), "D55");
  if (name == "D75") return named(daylight_illuminant(7500.0 * 1.4388 / 1.4380), "D75");
  for (const auto& t : tabulated()) {
    const std::string canonical = upper(t.name);
    // F1..F12 are the older spellings of FL1..FL12.
    const bool alias = canonical.starts_with("FL") && canonical.find('.') == std::string::npos &&
                       name.size() > 1 && name[0] == 'F' && name.compare(1, std::string::npos, canonical, 2) == 0;
    // An alias keeps the spelling it was asked by (F4 stays F4 in reports).
    if (name == canonical || alias)
      return named(detail::embedded_table(t.file).spectrum(t.column), alias ? name : std::string(t.name));
  }
  if (const double cct = kelvin_suffix(name, "D"); !std::isnan(cct)) return daylight_illuminant(cct);
  if (const double t = kelvin_suffix(name, "BB"); !std::isnan(t)) return blackbody(t);

  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const std::string& known : illuminant_names()) ranked.emplace_back(edit_distance(name, upper(known)), known);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string suggestions;
  for (std::size_t i = 0; i < 3 && i < ranked.size(); ++i) suggestions += (i ? ", " : "") + ranked[i].second;
  throw InputError("unknown illuminant '" + std::string(requested) + "'; nearest names: " + suggestions +
                   " (also D<T>K for daylight, BB<T>K for a blackbody, or a spectra file)");
}

}  // namespace spax
