// libFuzzer target for the .spax reader: any bytes must give a Material or an InputError,
// never a crash, a hang, a sanitizer report or a huge allocation.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "formats/material/spax_container.hpp"
#include "formats/material/spax_material.hpp"
#include "spectral/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // An in-memory file, so the reader runs its real pread path without touching the disk.
  const int fd = memfd_create("spax-fuzz", 0);
  if (fd < 0) return 0;
  if (size > 0 && ::write(fd, data, size) != static_cast<ssize_t>(size)) {
    ::close(fd);
    return 0;
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  try {
    const spax::Material m = spax::read_spax(path);
    (void)m;
  } catch (const spax::InputError&) {
  }
  try {
    // Tile by tile, as `spax info` and streaming readers do.
    const spax::SpaxReader reader(path);
    for (const spax::MapInfo& map : reader.maps())
      for (std::uint32_t ty = 0; ty < map.tiles_y(); ++ty)
        for (std::uint32_t tx = 0; tx < map.tiles_x(); ++tx) reader.read_tile(map, tx, ty);
  } catch (const spax::InputError&) {
  }
  ::close(fd);
  return 0;
}
