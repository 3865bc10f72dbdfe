// libFuzzer target for the manifest: the input replaces the manifest of a valid .spax file and
// the checksums are fixed, so the XML parser and the material checks (not just the checksums)
// meet arbitrary text. Any input must give a Material or an InputError.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "formats/material/spax_material.hpp"
#include "render/material/builtin_materials.hpp"
#include "spax_test_files.hpp"
#include "spectral/error.hpp"

namespace {
std::vector<std::uint8_t> seed_file() {
  const std::string path = "/tmp/spax-manifest-fuzz-seed-" + std::to_string(::getpid()) + ".spax";
  // The same file scripts/fuzz takes the seed manifest from (spax material builtin:tile --resolution 16).
  spax::write_spax(path, spax::builtin_material("tile", {16, 1, nullptr}));
  FILE* f = std::fopen(path.c_str(), "rb");
  std::vector<std::uint8_t> bytes;
  for (int c; (c = std::fgetc(f)) != EOF;) bytes.push_back(static_cast<std::uint8_t>(c));
  std::fclose(f);
  std::remove(path.c_str());
  return bytes;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::uint8_t> seed = seed_file();
  const std::vector<std::uint8_t> file =
      spax::test::with_manifest(seed, std::string(reinterpret_cast<const char*>(data), size), 1, 0);
  const int fd = memfd_create("spax-manifest-fuzz", 0);
  if (fd < 0) return 0;
  if (::write(fd, file.data(), file.size()) == static_cast<ssize_t>(file.size())) {
    try {
      spax::read_spax("/proc/self/fd/" + std::to_string(fd));
    } catch (const spax::InputError&) {
    }
  }
  ::close(fd);
  return 0;
}
