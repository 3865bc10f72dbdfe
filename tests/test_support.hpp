// Helpers shared by the unit tests: paths into the source tree, temporary folders.
#pragma once
#include <filesystem>
#include <string>

namespace spax {
class SvbrdfWard;
}

namespace spax::test {

// A file of the project's own source tree (e.g. "data/cie_tcs_5nm.csv").
std::filesystem::path source_path(const std::string& relative);

// A fresh empty folder, removed when the object goes out of scope.
class TempDir {
public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& path, const std::string& text);

// CHECKs that two SVBRDFs hold the same maps, grid and model, bit for bit.
void check_same_svbrdf(const SvbrdfWard& a, const SvbrdfWard& b);
std::string read_text(const std::filesystem::path& path);

}  // namespace spax::test
