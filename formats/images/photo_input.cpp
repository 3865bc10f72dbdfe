#include "formats/images/photo_input.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#include "formats/base/install_layout.hpp"
#include "formats/images/photo_plugin.h"
#include "spectral/error.hpp"

namespace spax {
namespace {

struct Plugin {
  SpaxPhotoRead read = nullptr;
  SpaxPhotoFree release = nullptr;
  std::string problem;  // why it could not be loaded
};

// $SPAX_PHOTO_PLUGIN, else lib/spax/ beside the spax library (build tree and install alike).
Plugin load_plugin() {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("SPAX_PHOTO_PLUGIN"); env && *env) candidates.emplace_back(env);
  candidates.push_back(spax_plugin_folder() / "libspax_photo.so");
  Plugin p;
  for (const auto& c : candidates) {
    if (!std::filesystem::exists(c)) continue;
    void* handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      p.problem = std::string("cannot load ") + c.string() + ": " + dlerror();
      continue;
    }
    auto version = reinterpret_cast<SpaxPhotoVersion>(dlsym(handle, "spax_photo_version"));
    p.read = reinterpret_cast<SpaxPhotoRead>(dlsym(handle, "spax_photo_read"));
    p.release = reinterpret_cast<SpaxPhotoFree>(dlsym(handle, "spax_photo_free"));
    if (version && p.read && p.release && version() == SPAX_PHOTO_PLUGIN_VERSION) return p;
    p = {nullptr, nullptr, c.string() + " is not spax's photo plugin of this version"};
  }
  if (p.problem.empty()) {
    p.problem = "spax's OpenImageIO plugin libspax_photo.so was not found (looked in";
    for (const auto& c : candidates) p.problem.append(" ").append(c.parent_path().string());
    p.problem += "; SPAX_PHOTO_PLUGIN names it)";
  }
  return p;
}

const Plugin& plugin() {
  static std::once_flag once;
  static Plugin p;
  std::call_once(once, [] { p = load_plugin(); });
  return p;
}

bool starts_like_png(const std::filesystem::path& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char s[8] = {};
  const bool png = std::fread(s, 1, 8, f) == 8 && std::memcmp(s, "\x89PNG\r\n\x1a\n", 8) == 0;
  std::fclose(f);
  return png;
}

std::optional<double> present(double v) { return std::isnan(v) ? std::nullopt : std::optional<double>(v); }

}  // namespace

Photo read_photo(const std::filesystem::path& path) {
  Photo photo;
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": cannot open: no such file");
  if (starts_like_png(path)) {
    photo.image = read_png(path);
    photo.format = "png";
    return photo;
  }
  const Plugin& p = plugin();
  if (!p.read) throw InputError(path.string() + ": not a PNG, and other formats need OpenImageIO: " + p.problem);
  SpaxPhoto raw{};
  char error[1024] = {};
  if (p.read(path.c_str(), &raw, error, sizeof error) != 0) throw InputError(path.string() + ": " + error);
  photo.image.width = raw.width, photo.image.height = raw.height, photo.image.channels = raw.channels, photo.image.bits = raw.bits;
  const std::size_t n = std::size_t(raw.width) * raw.height * raw.channels;
  if (raw.floats) photo.floating.assign(raw.floats, raw.floats + n);
  else photo.image.values.assign(raw.values, raw.values + n);
  photo.exposure_s = present(raw.exposure_s), photo.f_number = present(raw.f_number), photo.iso = present(raw.iso);
  photo.raw = raw.raw != 0;
  photo.format = raw.format;
  p.release(&raw);
  return photo;
}

}  // namespace spax
