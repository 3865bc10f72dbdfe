#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "formats/measured/brdf_measurement.hpp"
#include "formats/measured/merl_brdf.hpp"
#include "formats/measured/rgl_brdf.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Fields separated by commas and/or blanks.
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ',' || std::isspace(static_cast<unsigned char>(line[i])))) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ',' && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

constexpr const char* kAngles[4] = {"theta_i", "phi_i", "theta_s", "phi_s"};

Eigen::Vector3d direction(double theta, double phi) { return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)}; }

}  // namespace

BrdfMeasurement read_astm_brdf(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = detail::read_text_file(path);
  BrdfMeasurement m;
  m.source = file, m.format = "astm-e1392";
  long declared_points = -1;
  int column[4] = {-1, -1, -1, -1};  // theta_i, phi_i, theta_s, phi_s
  std::vector<int> channel_column;
  std::size_t columns = 0;
  for (const detail::NumberedLine& line : detail::split_lines(text)) {
    const std::string_view t = detail::trim(line.text);
    if (t.empty() || t.front() == '#') continue;
    const bool numeric = std::isdigit(static_cast<unsigned char>(t.front())) || t.front() == '-' || t.front() == '+' || t.front() == '.';
    if (!numeric) {
      const std::size_t space = t.find_first_of(" \t");
      const std::string key = std::string(t.substr(0, space));
      const std::string value = space == std::string_view::npos ? std::string() : std::string(detail::trim(t.substr(space)));
      if (key == "SAMPLE_NAME") m.name = value;
      if (key == "NUM_POINTS") {
        double n = 0;
        if (!detail::parse_finite(value, n) || n < 0 || n != std::floor(n)) throw input_error_at(file, line.number, "NUM_POINTS '" + value + "' is not a count");
        declared_points = static_cast<long>(n);
      }
      if (key == "VARS") {
        const auto names = fields(value);
        columns = names.size();
        for (std::size_t c = 0; c < names.size(); ++c) {
          const std::string n = lower(names[c]);
          bool angle = false;
          for (int a = 0; a < 4; ++a)
            if (n == kAngles[a]) column[a] = static_cast<int>(c), angle = true;
          if (angle) continue;
          std::string name(names[c]);
          if (n.size() > 2 && n.ends_with("nm")) {
            double nm = 0;
            if (!detail::parse_finite(n.substr(0, n.size() - 2), nm) || nm <= 0) throw input_error_at(file, line.number, "VARS: '" + name + "' is not a wavelength");
            m.wavelengths.push_back(nm);
          } else if (n != "r" && n != "g" && n != "b" && n != "y") {
            throw input_error_at(file, line.number, "VARS: column '" + name + "' is neither an angle (theta_i, phi_i, theta_s, phi_s), a band (<λ>nm), R, G, B nor Y");
          }
          m.channels.push_back(name);
          channel_column.push_back(static_cast<int>(c));
        }
        for (int a = 0; a < 4; ++a)
          if (column[a] < 0) throw input_error_at(file, line.number, std::string("VARS names no ") + kAngles[a] + " column");
        if (m.channels.empty()) throw input_error_at(file, line.number, "VARS names no BRDF column");
        if (!m.wavelengths.empty() && m.wavelengths.size() != m.channels.size()) throw input_error_at(file, line.number, "VARS mixes bands (<λ>nm) with R, G, B or Y");
        for (std::size_t i = 1; i < m.wavelengths.size(); ++i)
          if (!(m.wavelengths[i] > m.wavelengths[i - 1])) throw input_error_at(file, line.number, "VARS: the bands' wavelengths do not ascend");
      }
      continue;
    }
    if (columns == 0) throw input_error_at(file, line.number, "a data line before VARS named the columns");
    const auto f = fields(t);
    if (f.size() != columns)
      throw input_error_at(file, line.number, std::to_string(f.size()) + " values, but VARS names " + std::to_string(columns) + " columns");
    double v[4];
    for (int a = 0; a < 4; ++a)
      if (!detail::parse_finite(f[column[a]], v[a])) throw input_error_at(file, line.number, "'" + std::string(f[column[a]]) + "' is not an angle");
    if (!(v[0] >= 0 && v[0] < M_PI / 2) || !(v[2] >= 0 && v[2] < M_PI / 2))
      throw input_error_at(file, line.number, "theta_i " + format_number(v[0]) + ", theta_s " + format_number(v[2]) +
                                                  ": a direction outside the hemisphere (radians, in [0, π/2))");
    m.wi.push_back(direction(v[0], v[1]));
    m.wo.push_back(direction(v[2], v[3]));
    for (std::size_t c = 0; c < channel_column.size(); ++c) {
      double b = 0;
      const std::string_view field = f[channel_column[c]];
      if (!detail::parse_finite(field, b)) throw input_error_at(file, line.number, m.channels[c] + ": '" + std::string(field) + "' is not a number");
      if (b < 0) throw input_error_at(file, line.number, m.channels[c] + ": BRDF " + format_number(b) + " is negative");
      m.brdf.push_back(b);
    }
  }
  if (columns == 0) throw InputError(file + ": no VARS line (not an ASTM E1392-style point list)");
  if (m.points() == 0) throw InputError(file + ": no points");
  if (declared_points >= 0 && static_cast<std::size_t>(declared_points) != m.points())
    throw InputError(file + ": NUM_POINTS says " + std::to_string(declared_points) + " but the file holds " + std::to_string(m.points()));
  return m;
}

BrdfMeasurement read_brdf_measurement(const std::filesystem::path& path) {
  if (looks_like_merl(path)) return merl_measurement(read_merl(path), path.string());
  if (looks_like_rgl(path)) return rgl_measurement(RglBrdf(path), path.string());
  return read_astm_brdf(path);
}

}  // namespace spax
