// Reading a text file whole, bounded in size, and splitting it into numbered lines: the
// common first step of the CSV and CGATS readers.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace spax::detail {

struct NumberedLine {
  std::size_t number;  // 1-based
  std::string_view text;  // without the line ending
};

// The file's bytes; InputError if it cannot be read or exceeds max_bytes.
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes = std::size_t(1) << 30);
std::vector<NumberedLine> split_lines(std::string_view text);
std::string_view trim(std::string_view s);

// The shortest text that reads back to the same double (for files spax writes).
std::string shortest_number(double value);

// Strict decimal number: the whole field, finite. Returns false otherwise.
bool parse_finite(std::string_view field, double& value);

}  // namespace spax::detail
