// Command-line options of one subcommand: declared up front, so an unknown or malformed
// option is a clear usage error (exit 2) rather than something silently ignored.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spax::cli {

struct OptionSpec {
  std::string name;  // "--illuminant", or "-o"
  bool takes_value;
  int max_values = 1;  // > 1 for options such as --exposure-times T...
};

class Args {
public:
  // Parses argv[first..]; "--name=value" and "--name value" both work. Throws InputError.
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
  std::string command_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

}  // namespace spax::cli
