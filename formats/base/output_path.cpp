#include "formats/base/output_path.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "spectral/error.hpp"

namespace spax {
namespace {

namespace fs = std::filesystem;

// "a/b/" names the folder a/b.
fs::path without_trailing_slash(const fs::path& path) {
  return path.has_filename() || !path.has_parent_path() ? path : path.parent_path();
}

fs::path folder_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

// The file type of `path`, not_found when it is missing; InputError for any other failure to look.
fs::file_type type_of(const fs::path& shown, const fs::path& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec && s.type() != fs::file_type::not_found)
    throw InputError(shown.string() + ": cannot be written: cannot look at " + path.string() + ": " + ec.message());
  return s.type();
}

// Creating (and at once removing) a file is the only test that agrees with what the write will
// meet: access(2) ignores read-only mounts' details and says yes to root everywhere.
void probe_folder(const fs::path& shown, const fs::path& folder) {
  std::string name = (folder / ".spax-probe-XXXXXX").string();
  const int fd = mkstemp(name.data());
  if (fd < 0) throw InputError(shown.string() + ": cannot be written: cannot create files in " + folder.string() + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(name.c_str());
}

// The folder nearest to `path` that exists: where missing parents would be created.
fs::path nearest_existing_folder(const fs::path& shown, fs::path path) {
  while (true) {
    path = folder_of(path);
    const fs::file_type t = type_of(shown, path);
    if (t == fs::file_type::directory) return path;
    if (t != fs::file_type::not_found) throw InputError(shown.string() + ": cannot be written: " + path.string() + " is a file, not a folder");
  }
}

}  // namespace

void check_output(const fs::path& given, OutputKind kind) {
  if (given.empty()) throw InputError("an output path is empty");
  const fs::path path = without_trailing_slash(given);
  if (kind == OutputKind::File && !given.has_filename()) throw InputError(given.string() + ": names a folder; give a file name");
  const fs::file_type t = type_of(given, path);
  if (t == fs::file_type::not_found) return probe_folder(given, nearest_existing_folder(given, path));
  switch (kind) {
    case OutputKind::File:
      if (t == fs::file_type::directory) throw InputError(given.string() + ": is a folder; give a file name");
      return probe_folder(given, folder_of(path));  // replaced by a rename in its folder
    case OutputKind::NewFolder:
      throw InputError(given.string() + ": already exists; choose a new folder");
    case OutputKind::Folder:
      if (t != fs::file_type::directory) throw InputError(given.string() + ": exists and is not a folder");
      return probe_folder(given, path);
  }
}

void create_parent_folders(const fs::path& path) {
  const fs::path parent = without_trailing_slash(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string() + ": cannot create the folder: " + ec.message());
}

}  // namespace spax
