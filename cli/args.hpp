// Command-line options of one subcommand: declared up front, so an unknown or malformed
// option is a clear usage error (exit 2) rather than something silently ignored.
#pragma once
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formats/base/output_path.hpp"

namespace spax::cli {

struct OptionSpec {
  std::string name;  // "--illuminant", or "-o"
  bool takes_value;
  int max_values = 1;  // > 1 for options such as --exposure-times T...
  std::optional<OutputKind> output = std::nullopt;  // the option names an output of this kind
};

// An option whose value is where the command writes: Args checks it before the command starts.
inline OptionSpec output_option(std::string name, OutputKind kind) { return {std::move(name), true, 1, kind}; }

// Thrown by Args when `--options` is given: the command's declared options, for spax to print one
// a line (shell completion, and the test that keeps --help and docs/cli/ in step with them).
struct OptionsRequested : std::exception {
  std::vector<std::string> names;
  const char* what() const noexcept override { return "--options"; }
};

class Args {
public:
  // Parses argv[first..]; "--name=value" and "--name value" both work. Then checks every output
  // option given (check_output; two options naming one path are refused too), so a command
  // fails on a bad output path before any work. Throws InputError.
  Args(const std::vector<std::string>& argv, std::size_t first, const std::vector<OptionSpec>& specs,
       const std::string& command);

  bool flag(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> get(const std::string& name) const;
  // Every value given to an option that takes several (empty when absent).
  std::vector<std::string> values(const std::string& name) const;
  std::string get_or(const std::string& name, const std::string& fallback) const;
  std::string required(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  bool help() const { return help_; }

private:
  void check_outputs(const std::vector<OptionSpec>& specs) const;

  std::string command_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace spax::cli
