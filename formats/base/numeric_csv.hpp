// A CSV table of finite numbers under a header of unique names ('#' comment lines, delimiter
// ',' or ';' or tab). The base of the spectra CSV reader and of other numeric inputs.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace spax {

struct NumericTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> row_lines;  // source line of each row, for messages
  std::size_t header_line = 0;

  // Index of a column; throws InputError naming `source` and the columns there are.
  std::size_t column(std::string_view name, const std::string& source) const;
};

// Throws InputError "source:line: problem" for an empty file, a header without names or with
// a repeated name, a row of the wrong length, or a field that is not a finite number.
// At least min_columns columns and one data row are required.
NumericTable parse_numeric_csv(std::string_view text, const std::string& source, std::size_t min_columns = 1);

}  // namespace spax
