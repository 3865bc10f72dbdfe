#include "formats/base/numeric_csv.hpp"

#include <map>

#include "formats/base/text_lines.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

char detect_delimiter(std::string_view header) {
  for (char d : {',', ';', '\t'})
    if (header.find(d) != std::string_view::npos) return d;
  return ',';
}

std::vector<std::string_view> split_fields(std::string_view line, char delimiter) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    std::string_view field = detail::trim(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (field.size() >= 2 && field.front() == '"' && field.back() == '"') field = field.substr(1, field.size() - 2);
    fields.push_back(field);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return fields;
}

}  // namespace

std::size_t NumericTable::column(std::string_view name, const std::string& source) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw input_error_at(source, header_line, "missing column '" + std::string(name) + "' (the header has: " + known + ")");
}

NumericTable parse_numeric_csv(std::string_view text, const std::string& source, std::size_t min_columns) {
  NumericTable table;
  char delimiter = ',';
  bool have_header = false;
  for (const auto& [number, raw] : detail::split_lines(text)) {
    const std::string_view line = detail::trim(raw);
    if (line.empty() || line.front() == '#') continue;
    if (!have_header) {
      delimiter = detect_delimiter(line);
      const auto fields = split_fields(line, delimiter);
      std::map<std::string_view, std::size_t> seen;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty()) throw input_error_at(source, number, "column " + std::to_string(i + 1) + " has no name");
        if (auto [it, fresh] = seen.emplace(fields[i], i); !fresh)
          throw input_error_at(source, number, "column name '" + std::string(fields[i]) + "' appears twice (columns " +
                                                   std::to_string(it->second + 1) + " and " + std::to_string(i + 1) + ")");
        table.names.emplace_back(fields[i]);
      }
      if (table.names.size() < min_columns)
        throw input_error_at(source, number, "the header has " + std::to_string(table.names.size()) + " columns, at least " +
                                                 std::to_string(min_columns) + " are needed");
      table.header_line = number;
      have_header = true;
      continue;
    }
    const auto fields = split_fields(line, delimiter);
    if (fields.size() != table.names.size())
      throw input_error_at(source, number, "expected " + std::to_string(table.names.size()) + " fields as in the header, found " +
                                               std::to_string(fields.size()));
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (!detail::parse_finite(fields[i], row[i]))
        throw input_error_at(source, number, "column '" + table.names[i] + "': '" + std::string(fields[i]) +
                                                 "' is not a finite number");
    table.rows.push_back(std::move(row));
    table.row_lines.push_back(number);
  }
  if (!have_header) throw InputError(source + ": empty file (no header row, no data)");
  if (table.rows.empty()) throw input_error_at(source, table.header_line, "a header but no data rows");
  return table;
}

}  // namespace spax
