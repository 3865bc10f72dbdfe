// Atomic file output: write to a temporary file beside the target, fsync, then rename, so a
// failure never leaves a partial file under the target's name. Both classes create the target's
// missing parent folders first, as `mkdir -p` would.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace spax {

// A temporary file ".NAME.tmp-XXXXXX" beside the target for writers that open files by name
// (OpenEXR, libpng, …). commit() renames it into place; otherwise the destructor removes it.
class AtomicOutput {
public:
  explicit AtomicOutput(const std::filesystem::path& target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& temporary() const { return temporary_; }
  void commit();  // fsyncs the temporary file, then renames it; InputError on failure

private:
  std::filesystem::path target_;
  std::string temporary_;
  bool committed_ = false;
};

// The same for a folder of outputs: ".NAME.tmp-XXXXXX" beside a target that must not exist yet,
// renamed into place by commit(), removed with everything in it otherwise.
class AtomicFolder {
public:
  explicit AtomicFolder(const std::filesystem::path& target);  // InputError if target exists
  ~AtomicFolder();
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  const std::filesystem::path& path() const { return temporary_; }
  void commit();

private:
  std::filesystem::path target_, temporary_;
  bool committed_ = false;
};

// Replaces `path` with `content` atomically; throws InputError naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace spax
