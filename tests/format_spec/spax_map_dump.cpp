// spax's own reading of .spax maps, for the reader written from docs/format.md alone
// (tests/format_spec/spec_reader.py) to be compared with: for every map of FILE.spax, writes
// OUT_DIR/NAME.raw (read_map's bytes: row-major, channels interleaved, the stored dtype) and
// prints "NAME DTYPE WIDTH HEIGHT CHANNELS TILES" per line.
#include <cstdio>
#include <fstream>
#include <string>

#include "formats/material/spax_container.hpp"
#include "spectral/error.hpp"

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: spax_map_dump FILE.spax OUT_DIR\n"), 2;
  try {
    const spax::SpaxReader reader(argv[1]);
    for (const spax::MapInfo& m : reader.maps()) {
      const std::vector<std::uint8_t> bytes = reader.read_map(m);
      std::ofstream out(std::string(argv[2]) + "/" + m.name + ".raw", std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      if (!out) return std::fprintf(stderr, "spax_map_dump: cannot write %s/%s.raw\n", argv[2], m.name.c_str()), 1;
      std::printf("%s %s %u %u %u %zu\n", m.name.c_str(), spax::dtype_name(m.dtype).c_str(), m.width, m.height, m.channels, m.chunks.size());
    }
  } catch (const spax::InputError& e) {
    return std::fprintf(stderr, "spax_map_dump: %s\n", e.what()), 2;
  }
  return 0;
}
