#include "formats/spectra/cgats.hpp"

#include <cstdio>
#include <cstring>
#include <map>

#include "formats/base/text_lines.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

// Whitespace-separated tokens; double quotes group a token and are removed.
std::vector<std::string> tokenize(std::string_view line, const std::string& source, std::size_t number) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    if (line[i] == '#') break;  // comment to end of line
    std::string token;
    if (line[i] == '"') {
      const std::size_t close = line.find('"', i + 1);
      if (close == std::string_view::npos) throw input_error_at(source, number, "unterminated quoted string");
      token = std::string(line.substr(i + 1, close - i - 1));
      i = close + 1;
    } else {
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      token = std::string(line.substr(start, i - start));
    }
    tokens.push_back(std::move(token));
  }
  return tokens;
}

bool spectral_field_wavelength(const std::string& field, double& nm) {
  for (const char* prefix : {"SPEC_", "nm", "NM_"}) {
    const std::string p(prefix);
    if (field.size() > p.size() && field.compare(0, p.size(), p) == 0 && detail::parse_finite(field.substr(p.size()), nm))
      return nm > 0;
  }
  return false;
}

}  // namespace

const std::string* CgatsTable::keyword(std::string_view name) const {
  for (const auto& [k, v] : keywords)
    if (k == name) return &v;
  return nullptr;
}

int CgatsTable::field_index(std::string_view name) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<CgatsTable> parse_cgats(std::string_view text, const std::string& source) {
  enum class State { Identifier, Header, Format, Data };
  std::vector<CgatsTable> tables;
  State state = State::Identifier;
  std::size_t last_line = 0;
  for (const auto& [number, raw] : detail::split_lines(text)) {
    last_line = number;
    const std::vector<std::string> tokens = tokenize(raw, source, number);
    if (tokens.empty()) continue;
    switch (state) {
      case State::Identifier:
        tables.emplace_back();
        tables.back().identifier = tokens[0];
        state = State::Header;
        break;
      case State::Header:
        if (tokens[0] == "BEGIN_DATA_FORMAT") {
          state = State::Format;
        } else if (tokens[0] == "BEGIN_DATA") {
          if (tables.back().fields.empty()) throw input_error_at(source, number, "BEGIN_DATA before any BEGIN_DATA_FORMAT");
          state = State::Data;
        } else if (tokens[0] != "KEYWORD") {
          std::string value;
          for (std::size_t i = 1; i < tokens.size(); ++i) value += (i > 1 ? " " : "") + tokens[i];
          tables.back().keywords.emplace_back(tokens[0], value);
        }
        break;
      case State::Format:
        for (const auto& t : tokens) {
          if (t == "END_DATA_FORMAT") {
            state = State::Header;
            break;
          }
          tables.back().fields.push_back(t);
        }
        break;
      case State::Data: {
        if (tokens[0] == "END_DATA") {
          state = State::Identifier;
          break;
        }
        CgatsTable& table = tables.back();
        if (tokens.size() != table.fields.size())
          throw input_error_at(source, number, "expected " + std::to_string(table.fields.size()) +
                                                   " values as in BEGIN_DATA_FORMAT, found " + std::to_string(tokens.size()));
        table.rows.push_back(tokens);
        table.row_lines.push_back(number);
        break;
      }
    }
  }
  if (tables.empty()) throw InputError(source + ": empty file (no CGATS identifier line)");
  if (state == State::Format) throw input_error_at(source, last_line, "file ends inside BEGIN_DATA_FORMAT");
  if (state == State::Data) throw input_error_at(source, last_line, "file ends inside BEGIN_DATA (no END_DATA)");
  for (const CgatsTable& table : tables) {
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < table.fields.size(); ++i)
      if (!seen.emplace(table.fields[i], i).second)
        throw InputError(source + ": field '" + table.fields[i] + "' appears twice in BEGIN_DATA_FORMAT");
    if (const std::string* sets = table.keyword("NUMBER_OF_SETS"); sets && *sets != std::to_string(table.rows.size()))
      throw InputError(source + ": NUMBER_OF_SETS says " + *sets + " but the table has " + std::to_string(table.rows.size()) +
                       " rows");
  }
  return tables;
}

SpectralTable spectra_from_cgats(const std::vector<CgatsTable>& tables, const std::string& source) {
  for (const CgatsTable& table : tables) {
    std::vector<std::pair<double, std::size_t>> spectral;  // (nm, field index)
    for (std::size_t i = 0; i < table.fields.size(); ++i)
      if (double nm = 0; spectral_field_wavelength(table.fields[i], nm)) spectral.emplace_back(nm, i);
    if (spectral.empty()) continue;
    for (std::size_t k = 1; k < spectral.size(); ++k)
      if (!(spectral[k].first > spectral[k - 1].first))
        throw InputError(source + ": spectral field " + table.fields[spectral[k].second] + " does not increase in wavelength");
    if (table.rows.empty()) throw InputError(source + ": the spectral table has no data rows");

    // ArgyllCMS keeps reflective and transmissive spectra in percent.
    const std::string* meas_type = table.keyword("MEAS_TYPE");
    const bool percent = table.identifier == "CTI3" ||
                         (meas_type && (*meas_type == "REFLECTIVE" || *meas_type == "TRANSMISSIVE"));
    double norm = percent ? 100.0 : 1.0;
    if (const std::string* n = table.keyword("SPECTRAL_NORM")) {
      if (!detail::parse_finite(*n, norm) || !(norm > 0))
        throw InputError(source + ": SPECTRAL_NORM '" + *n + "' is not a positive number");
    }
    int name_field = table.field_index("SAMPLE_NAME");
    if (name_field < 0) name_field = table.field_index("SAMPLE_ID");

    SpectralTable out;
    for (const auto& [nm, index] : spectral) out.wavelengths.push_back(nm);
    std::map<std::string, std::size_t> seen;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      std::string name = name_field >= 0 ? table.rows[r][static_cast<std::size_t>(name_field)] : std::to_string(r + 1);
      if (!seen.emplace(name, r).second)
        throw input_error_at(source, table.row_lines[r], "sample name '" + name + "' appears twice");
      std::vector<double> values;
      for (const auto& [nm, index] : spectral) {
        double v = 0;
        if (!detail::parse_finite(table.rows[r][index], v))
          throw input_error_at(source, table.row_lines[r], "field " + table.fields[index] + ": '" + table.rows[r][index] +
                                                               "' is not a finite number");
        values.push_back(v / norm);
      }
      out.names.push_back(std::move(name));
      out.columns.push_back(std::move(values));
    }
    return out;
  }
  throw InputError(source + ": no spectral fields (SPEC_<nm>) in any table");
}

ChartReference chart_reference_from_cgats(const std::vector<CgatsTable>& tables, const std::string& source, const Eigen::Vector3d& white) {
  for (const CgatsTable& table : tables) {
    const int x = table.field_index("XYZ_X"), y = table.field_index("XYZ_Y"), z = table.field_index("XYZ_Z");
    const int l = table.field_index("LAB_L"), a = table.field_index("LAB_A"), b = table.field_index("LAB_B");
    const bool has_xyz = x >= 0 && y >= 0 && z >= 0, has_lab = l >= 0 && a >= 0 && b >= 0;
    if (!has_xyz && !has_lab) continue;
    int name_field = table.field_index("SAMPLE_NAME");
    if (name_field < 0) name_field = table.field_index("SAMPLE_ID");
    if (name_field < 0) name_field = table.field_index("SAMPLE_LOC");
    ChartReference out;
    std::map<std::string, std::size_t> seen;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      std::string name = name_field >= 0 ? table.rows[r][static_cast<std::size_t>(name_field)] : std::to_string(r + 1);
      if (!seen.emplace(name, r).second) throw input_error_at(source, table.row_lines[r], "sample name '" + name + "' appears twice");
      Eigen::Vector3d v;
      const int fields[3] = {has_xyz ? x : l, has_xyz ? y : a, has_xyz ? z : b};
      for (int k = 0; k < 3; ++k) {
        const std::string& text = table.rows[r][static_cast<std::size_t>(fields[k])];
        if (!detail::parse_finite(text, v[k]))
          throw input_error_at(source, table.row_lines[r], "field " + table.fields[static_cast<std::size_t>(fields[k])] + ": '" + text + "' is not a finite number");
      }
      out.names.push_back(std::move(name));
      out.xyz.push_back(has_xyz ? v : lab_to_xyz(v, white));
    }
    if (out.names.empty()) throw InputError(source + ": the colour table has no data rows");
    return out;
  }
  throw InputError(source + ": no XYZ_X/XYZ_Y/XYZ_Z or LAB_L/LAB_A/LAB_B fields in any table");
}

std::string format_spectra_cgats(const SpectralTable& table, const std::string& descriptor, bool emission) {
  std::string out = "SPECT\n\nDESCRIPTOR \"" + descriptor + "\"\nORIGINATOR \"spax\"\n";
  char buffer[64];
  auto keyword = [&](const char* name, const std::string& value) {
    out += std::string("KEYWORD \"") + name + "\"\n" + name + " \"" + value + "\"\n";
  };
  keyword("SPECTRAL_BANDS", std::to_string(table.wavelengths.size()));
  std::snprintf(buffer, sizeof buffer, "%.6f", table.wavelengths.front());
  keyword("SPECTRAL_START_NM", buffer);
  std::snprintf(buffer, sizeof buffer, "%.6f", table.wavelengths.back());
  keyword("SPECTRAL_END_NM", buffer);
  // Reflectances in percent, as ArgyllCMS reads them whatever SPECTRAL_NORM says.
  const double scale = emission ? 1.0 : 100.0;
  keyword("SPECTRAL_NORM", emission ? "1.000000" : "100.000000");
  keyword("MEAS_TYPE", emission ? "EMISSION" : "REFLECTIVE");
  out += "\nNUMBER_OF_FIELDS " + std::to_string(table.wavelengths.size() + 1) + "\nBEGIN_DATA_FORMAT\nSAMPLE_ID";
  for (double nm : table.wavelengths) {
    std::snprintf(buffer, sizeof buffer, " SPEC_%g", nm);
    out += buffer;
  }
  out += "\nEND_DATA_FORMAT\n\nNUMBER_OF_SETS " + std::to_string(table.names.size()) + "\nBEGIN_DATA\n";
  for (std::size_t i = 0; i < table.names.size(); ++i) {
    out += "\"" + table.names[i] + "\"";
    for (double v : table.columns[i]) {
      std::snprintf(buffer, sizeof buffer, " %.10g", v * scale);
      out += buffer;
      // ArgyllCMS types a field by its text: "100" is an integer and refused where a float is due.
      if (!std::strpbrk(buffer, ".eEn")) out += ".0";
    }
    out += "\n";
  }
  out += "END_DATA\n";
  return out;
}

}  // namespace spax
