// Output paths checked before any work: a command that will compute for minutes first makes sure
// it can put its result where the user asked, so no minute is lost to a typo or a read-only disk.
// The checks create nothing; missing parent folders are made when the output is written
// (create_parent_folders, called by AtomicOutput and AtomicFolder), as `mkdir -p` would.
#pragma once
#include <filesystem>
#include <string>

namespace spax {

enum class OutputKind {
  File,       // replaced atomically if it exists; must not be a folder
  NewFolder,  // a folder that must not exist yet (built beside it, renamed into place)
  Folder,     // a folder whose files are written or replaced; created if missing
};

// Throws InputError naming `path` and the reason when the output cannot be made there: a parent
// that is a file, a folder where a file goes (or the reverse), an existing NewFolder, or a folder
// in which no file can be created (probed with a temporary file that is removed at once, so
// read-only file systems and permissions are caught as they apply to this process, root included).
void check_output(const std::filesystem::path& path, OutputKind kind);

// Makes every missing folder above `path` (not `path` itself); InputError naming the folder on failure.
void create_parent_folders(const std::filesystem::path& path);

}  // namespace spax
