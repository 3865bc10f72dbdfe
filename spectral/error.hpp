// InputError: the one exception type for input spax refuses (a file, an option, a value).
// Its message names what and where; the CLI prints it and exits with code 2.
#pragma once
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace spax {

class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// "file:line: message", the form compilers use, so editors can jump to the place.
inline InputError input_error_at(const std::string& file, std::size_t line, const std::string& message) {
  return InputError(file + ":" + std::to_string(line) + ": " + message);
}

// A number as people write it in messages: 400, 0.5, 1e-07 (not 400.000000).
inline std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

// A number with a fixed count of decimals, for tables and messages people read ("5.67").
inline std::string format_fixed(double value, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace spax
