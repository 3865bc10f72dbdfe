#include "cli/args.hpp"

#include <filesystem>

#include "spectral/error.hpp"

namespace spax::cli {

Args::Args(const std::vector<std::string>& argv, std::size_t first, const std::vector<OptionSpec>& specs,
           const std::string& command)
    : command_(command) {
  for (std::size_t i = first; i < argv.size(); ++i) {
    std::string token = argv[i];
    if (token == "--help" || token == "-h") {
      help_ = true;
      continue;
    }
    if (token == "--options") {
      OptionsRequested listing;
      for (const auto& s : specs) listing.names.push_back(s.name);
      throw listing;
    }
    if (token.size() < 2 || token[0] != '-' || (token[1] >= '0' && token[1] <= '9') || token[1] == '.') {
      positional_.push_back(token);
      continue;
    }
    std::optional<std::string> inline_value;
    if (const auto eq = token.find('='); eq != std::string::npos) {
      inline_value = token.substr(eq + 1);
      token.resize(eq);
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == token) spec = &s;
    if (!spec) throw InputError(command_ + ": unknown option '" + token + "' (see " + command_ + " --help)");
    auto& slot = values_[token];
    if (!spec->takes_value) {
      if (inline_value) throw InputError(command_ + ": option " + token + " takes no value");
      continue;
    }
    if (inline_value) {
      slot.push_back(*inline_value);
      continue;
    }
    int taken = 0;
    while (taken < spec->max_values && i + 1 < argv.size()) {
      const std::string& next = argv[i + 1];
      const bool is_option = next.size() > 1 && next[0] == '-' && !(next[1] >= '0' && next[1] <= '9') && next[1] != '.';
      if (is_option) break;
      slot.push_back(next);
      ++i;
      ++taken;
    }
    if (taken == 0) throw InputError(command_ + ": option " + token + " needs a value");
  }
  if (!help_) check_outputs(specs);
}

void Args::check_outputs(const std::vector<OptionSpec>& specs) const {
  std::map<std::filesystem::path, std::pair<std::string, std::string>> seen;  // absolute path → option, value
  for (const auto& s : specs) {
    const auto value = s.output ? get(s.name) : std::nullopt;
    if (!value) continue;
    check_output(*value, *s.output);
    auto key = std::filesystem::absolute(*value).lexically_normal();
    if (!key.has_filename()) key = key.parent_path();  // "out/" and "out" are one folder
    if (const auto [it, inserted] = seen.emplace(key, std::pair(s.name, *value)); !inserted)
      throw InputError(command_ + ": " + it->second.first + " " + it->second.second + " and " + s.name + " " + *value +
                       " name the same file; give each output its own path");
  }
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
  return get(name).value_or(fallback);
}

std::string Args::required(const std::string& name) const {
  if (auto v = get(name)) return *v;
  throw InputError(command_ + ": missing required option " + name + " (see " + command_ + " --help)");
}

}  // namespace spax::cli
