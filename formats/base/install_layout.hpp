// Where spax's run-time files are: found from the spax library's own location, so a build
// tree, an installed prefix and a moved prefix all work, and nothing points back into the
// source or build tree. The layout is install's: <libdir>/spax/ (plugins), <datadir>/spax/.
#pragma once
#include <filesystem>

namespace spax {

// share/spax/ (three.js for spax view's pages, with its licence).
std::filesystem::path spax_data_folder();
// lib/spax/ (libspax_photo.so, the OpenImageIO plugin).
std::filesystem::path spax_plugin_folder();

}  // namespace spax
