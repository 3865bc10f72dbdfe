#include "spectral/embedded_data.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace spax::detail {

std::string_view embedded_file(std::string_view name) {
  for (std::size_t i = 0; i < kEmbeddedFileCount; ++i)
    if (name == kEmbeddedFiles[i].name) return kEmbeddedFiles[i].content;
  throw std::logic_error("data file not embedded in this build: " + std::string(name));
}

static SpectralTable parse_trusted_table(std::string_view text) {
  SpectralTable table;
  std::istringstream in{std::string(text)};
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string field;
    std::size_t column = 0;
    while (std::getline(fields, field, ',')) {
      if (header) {
        if (column > 0) table.names.push_back(field);
      } else if (column == 0) {
        table.wavelengths.push_back(std::strtod(field.c_str(), nullptr));
      } else {
        table.columns[column - 1].push_back(std::strtod(field.c_str(), nullptr));
      }
      ++column;
    }
    if (header) table.columns.resize(table.names.size());
    header = false;
  }
  return table;
}

const SpectralTable& embedded_table(std::string_view name) {
  static std::mutex mutex;
  static std::map<std::string, SpectralTable, std::less<>> cache;
  std::lock_guard lock(mutex);
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(std::string(name), parse_trusted_table(embedded_file(name))).first;
  return it->second;
}

}  // namespace spax::detail
