// The .spax container (docs/format.md): a fixed header, chunks of filtered, Zstandard-compressed
// map tiles each with a SHA-256, an XML manifest and a chunk table. Streaming writer; reader
// with random access to one tile of one map, which never trusts the file.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "formats/base/atomic_file.hpp"
#include "formats/base/sha256.hpp"
#include "formats/base/xml_tree.hpp"
#include "spax/version.hpp"

namespace spax {

inline constexpr std::uint16_t kSpaxMajor = SPAX_FORMAT_VERSION_MAJOR, kSpaxMinor = SPAX_FORMAT_VERSION_MINOR;

enum class Dtype : std::uint8_t { F32, F16, U8, U16, U32 };  // u32: format 1.1 (mesh faces)
std::size_t dtype_size(Dtype dtype);
std::string dtype_name(Dtype dtype);
bool dtype_by_name(std::string_view name, Dtype& dtype);

struct MapInfo {
  std::string name, meaning;
  Dtype dtype = Dtype::F32;
  std::uint32_t width = 0, height = 0, channels = 1, tile = 256;
  std::vector<std::uint32_t> chunks;  // one per tile, row-major over tiles

  std::uint32_t tiles_x() const { return (width + tile - 1) / tile; }
  std::uint32_t tiles_y() const { return (height + tile - 1) / tile; }
  std::uint32_t tile_width(std::uint32_t tx) const { return std::min(tile, width - tx * tile); }
  std::uint32_t tile_height(std::uint32_t ty) const { return std::min(tile, height - ty * tile); }
  std::uint64_t tile_bytes(std::uint32_t tx, std::uint32_t ty) const {
    return std::uint64_t(tile_width(tx)) * tile_height(ty) * channels * dtype_size(dtype);
  }
};

struct ChunkEntry {
  std::uint64_t offset = 0, stored = 0, raw = 0;
  std::uint8_t codec = 1, filter = 0, element = 1;
  Sha256Digest digest{};
};

class SpaxWriter {
public:
  SpaxWriter(const std::filesystem::path& path, int level);
  ~SpaxWriter();
  // Adds a map; produce(tx, ty) gives the tile's raw bytes (row-major, channels interleaved).
  // Tiles are compressed a few at a time on all cores and written in order (the bytes do not
  // depend on the thread count), so memory stays bounded by a few tiles. produce must be
  // callable from several threads at once.
  void add_map(MapInfo info, const std::function<std::vector<std::uint8_t>(std::uint32_t, std::uint32_t)>& produce);
  const std::vector<MapInfo>& maps() const { return maps_; }
  // Writes the manifest (which must reference the maps' chunks), the table and the header,
  // then renames the file into place.
  void finish(const std::string& manifest);

private:
  std::filesystem::path path_;
  AtomicOutput output_;
  int fd_ = -1, level_;
  std::uint64_t position_ = 0;
  std::vector<MapInfo> maps_;
  std::vector<ChunkEntry> chunks_;
};

class SpaxReader {
public:
  // Reads and checks header, chunk table and manifest; InputError naming the problem.
  explicit SpaxReader(const std::filesystem::path& path);
  ~SpaxReader();
  SpaxReader(const SpaxReader&) = delete;
  SpaxReader& operator=(const SpaxReader&) = delete;

  std::uint16_t major() const { return major_; }
  std::uint16_t minor() const { return minor_; }
  const std::string& manifest_text() const { return manifest_; }
  const XmlNode& manifest() const { return root_; }
  const std::vector<MapInfo>& maps() const { return maps_; }
  const MapInfo* find_map(std::string_view name) const;
  const MapInfo& map(std::string_view name) const;  // InputError if absent
  const std::vector<ChunkEntry>& chunks() const { return chunks_; }
  std::uint64_t file_size() const { return size_; }

  // One tile's raw bytes, checked against its SHA-256 and bounded by its declared size.
  std::vector<std::uint8_t> read_tile(const MapInfo& map, std::uint32_t tx, std::uint32_t ty) const;
  // Every tile of a map, decoded on `threads` threads with reused buffers; visit(tx, ty, bytes)
  // must only write where that tile goes. The first error is rethrown after all stop.
  using TileVisitor = std::function<void(std::uint32_t, std::uint32_t, std::span<const std::uint8_t>)>;
  void read_tiles(const MapInfo& map, const TileVisitor& visit, unsigned threads = 0) const;
  // The whole map, row-major, channels interleaved.
  std::vector<std::uint8_t> read_map(const MapInfo& map) const;
  // SHA-256 of a chunk's stored bytes as read now (for `spax info`).
  bool chunk_intact(std::uint32_t chunk) const;

private:
  struct Scratch {
    std::vector<std::uint8_t> stored, decoded, raw;
  };
  void decode_tile(const MapInfo& map, std::uint32_t tx, std::uint32_t ty, Scratch& scratch) const;
  void read_at(std::uint64_t offset, void* data, std::uint64_t size, const std::string& what) const;
  std::string where(const MapInfo& map, std::uint32_t tx, std::uint32_t ty) const;
  std::string source_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::uint16_t major_ = 0, minor_ = 0;
  std::string manifest_;
  XmlNode root_;
  std::vector<ChunkEntry> chunks_;
  std::vector<MapInfo> maps_;
};

// The <map> elements of a manifest, as the writer's maps() describe them.
std::string map_elements_xml(const std::vector<MapInfo>& maps, const std::string& indent);

}  // namespace spax
