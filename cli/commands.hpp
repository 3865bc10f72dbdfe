// The spax subcommands, one function each, called by main with the full argument list.
// Each returns the process exit code; InputError escapes to main, which prints it (exit 2).
#pragma once
#include <string>
#include <vector>

namespace spax::cli {

int run_color(const std::vector<std::string>& argv);

// Shared text of `spax help`.
std::string overview_help();

}  // namespace spax::cli
