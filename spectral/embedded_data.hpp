// Access to the reference tables of data/ that the build compiles into the library.
// Parsing here is of trusted, compiled-in text; files from users are parsed in formats/.
#pragma once
#include <cstddef>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace spax::detail {

struct EmbeddedFile {
  const char* name;
  const char* content;
};
extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

// The text of data/<name>; throws std::logic_error if the build did not embed it.
std::string_view embedded_file(std::string_view name);

// data/<name> as a table: '#' lines skipped, a header row, then comma-separated numbers.
const SpectralTable& embedded_table(std::string_view name);

}  // namespace spax::detail
