#include "formats/base/install_layout.hpp"

#include <dlfcn.h>

namespace spax {
namespace {

// The folder of the object holding this code: libspax_formats.so in a shared build (whoever
// loaded it: spax, a user's program, Python), the executable in a static one.
std::filesystem::path own_folder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&own_folder), &info) && info.dli_fname && *info.dli_fname)
    return std::filesystem::weakly_canonical(info.dli_fname).parent_path();
  std::error_code ec;
  return std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
}

}  // namespace

// SPAX_DATA_FROM_HERE and SPAX_PLUGINS_FROM_HERE: relative paths from that folder, computed by
// CMake from the install directories (formats/CMakeLists.txt).
std::filesystem::path spax_data_folder() { return (own_folder() / SPAX_DATA_FROM_HERE).lexically_normal(); }
std::filesystem::path spax_plugin_folder() { return (own_folder() / SPAX_PLUGINS_FROM_HERE).lexically_normal(); }

}  // namespace spax
