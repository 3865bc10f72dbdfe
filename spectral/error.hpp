// InputError: the one exception type for input spax refuses (a file, an option, a value).
// Its message names what and where; the CLI prints it and exits with code 2.
#pragma once
#include <cstddef>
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

}  // namespace spax
