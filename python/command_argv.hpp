// A command's options from Python: spax/__init__.py turns keyword arguments into the command
// line's tokens ("--spp", "4"), and they are parsed by the command's own Args and specs, so
// Python takes exactly the options the command does and gets the same messages.
#pragma once
#include <string>
#include <vector>

#include "cli/args.hpp"

namespace spax::python {

inline cli::Args command_args(const std::string& command, const std::vector<std::string>& positional, const std::vector<std::string>& options,
                              const std::vector<cli::OptionSpec>& specs) {
  std::vector<std::string> argv = {"spax", command};
  argv.insert(argv.end(), positional.begin(), positional.end());
  argv.insert(argv.end(), options.begin(), options.end());
  return cli::Args(argv, 2, specs, "spax " + command);
}

}  // namespace spax::python
