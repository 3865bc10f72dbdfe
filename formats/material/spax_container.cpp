#include "formats/material/spax_container.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'S', 'P', 'A', 'X', '\r', '\n', 0x1a};
constexpr std::size_t kHeaderSize = 64, kEntrySize = 64;
constexpr std::uint32_t kMaxSide = 65536, kMaxChannels = 4096;
constexpr std::uint64_t kMaxTileBytes = std::uint64_t(256) << 20;
constexpr std::uint64_t kMaxMapBytes = std::uint64_t(16) << 30;  // whole-map reads; larger maps go tile by tile

void put_u16(std::uint8_t* p, std::uint16_t v) { for (int i = 0; i < 2; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i)); }
void put_u64(std::uint8_t* p, std::uint64_t v) { for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i)); }
std::uint16_t get_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }
std::uint64_t get_u64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | p[i];
  return v;
}

// Byte shuffle: byte b of element i goes to b * count + i.
std::vector<std::uint8_t> shuffle(const std::vector<std::uint8_t>& in, std::size_t element) {
  const std::size_t count = in.size() / element;
  std::vector<std::uint8_t> out(in.size());
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t b = 0; b < element; ++b) out[b * count + i] = in[i * element + b];
  return out;
}
std::array<std::uint8_t, kEntrySize> encode_entry(const ChunkEntry& c) {
  std::array<std::uint8_t, kEntrySize> e{};
  put_u64(&e[0], c.offset);
  put_u64(&e[8], c.stored);
  put_u64(&e[16], c.raw);
  e[24] = c.codec, e[25] = c.filter, e[26] = c.element;
  std::memcpy(&e[32], c.digest.data(), 32);
  return e;
}

bool parse_u32(const std::string* text, std::uint32_t& value) {
  if (!text) return false;
  auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
  return ec == std::errc() && ptr == text->data() + text->size();
}

}  // namespace

std::size_t dtype_size(Dtype d) {
  switch (d) {
    case Dtype::F32: return 4;
    case Dtype::F16: return 2;
    case Dtype::U8: return 1;
    case Dtype::U16: return 2;
    case Dtype::U32: return 4;
  }
  return 1;
}

std::string dtype_name(Dtype d) {
  switch (d) {
    case Dtype::F32: return "f32";
    case Dtype::F16: return "f16";
    case Dtype::U8: return "u8";
    case Dtype::U16: return "u16";
    case Dtype::U32: return "u32";
  }
  return "?";
}

bool dtype_by_name(std::string_view name, Dtype& d) {
  for (Dtype c : {Dtype::F32, Dtype::F16, Dtype::U8, Dtype::U16, Dtype::U32})
    if (name == dtype_name(c)) return d = c, true;
  return false;
}

std::string map_elements_xml(const std::vector<MapInfo>& maps, const std::string& indent) {
  std::string out;
  for (const MapInfo& m : maps) {
    out += indent + "<map name=\"" + xml_escape(m.name) + "\" dtype=\"" + dtype_name(m.dtype) + "\" width=\"" +
           std::to_string(m.width) + "\" height=\"" + std::to_string(m.height) + "\" channels=\"" + std::to_string(m.channels) +
           "\" tile=\"" + std::to_string(m.tile) + "\" meaning=\"" + xml_escape(m.meaning) + "\">\n";
    for (std::uint32_t ty = 0; ty < m.tiles_y(); ++ty)
      for (std::uint32_t tx = 0; tx < m.tiles_x(); ++tx)
        out += indent + "  <tile x=\"" + std::to_string(tx) + "\" y=\"" + std::to_string(ty) + "\" chunk=\"" +
               std::to_string(m.chunks[ty * m.tiles_x() + tx]) + "\"/>\n";
    out += indent + "</map>\n";
  }
  return out;
}

// ---------------------------------------------------------------------------- writer

SpaxWriter::SpaxWriter(const std::filesystem::path& path, int level) : path_(path), output_(path), level_(level) {
  if (level < 1 || level > 19) throw InputError("--level " + std::to_string(level) + ": Zstandard levels are 1..19");
  fd_ = ::open(output_.temporary().c_str(), O_WRONLY | O_TRUNC);
  if (fd_ < 0) throw InputError(path.string() + ": cannot open for writing: " + std::strerror(errno));
  const std::uint8_t zeros[kHeaderSize] = {};
  if (::write(fd_, zeros, kHeaderSize) != static_cast<ssize_t>(kHeaderSize)) throw InputError(path.string() + ": write failed");
  position_ = kHeaderSize;
}

SpaxWriter::~SpaxWriter() {
  if (fd_ >= 0) ::close(fd_);
}

static void write_all(int fd, const void* data, std::size_t size, const std::filesystem::path& path) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(path.string() + ": write failed: " + std::strerror(errno));
    p += n, size -= static_cast<std::size_t>(n);
  }
}

void SpaxWriter::add_map(MapInfo info, const std::function<std::vector<std::uint8_t>(std::uint32_t, std::uint32_t)>& produce) {
  if (info.width == 0 || info.height == 0 || info.width > kMaxSide || info.height > kMaxSide || info.channels == 0 ||
      info.channels > kMaxChannels || info.tile == 0)
    throw std::invalid_argument("SpaxWriter: map '" + info.name + "' has an unsupported shape");
  if (info.tile_bytes(0, 0) > kMaxTileBytes)  // a reader would refuse the file
    throw InputError(path_.string() + ": map '" + info.name + "': a tile of " + std::to_string(info.tile_width(0)) + " x " + std::to_string(info.tile_height(0)) +
                     " x " + std::to_string(info.channels) + " is over the 256 MiB a tile may hold; choose smaller tiles");
  info.chunks.clear();
  const std::size_t element = dtype_size(info.dtype), tiles = std::size_t(info.tiles_x()) * info.tiles_y();
  const unsigned threads = default_thread_count();
  struct Compressed {
    ChunkEntry entry;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Compressed> batch(threads);
  for (std::size_t first = 0; first < tiles; first += threads) {
    const std::size_t count = std::min<std::size_t>(threads, tiles - first);
    parallel_for(
        count,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t b = begin; b < end; ++b) {
            const std::uint32_t tx = static_cast<std::uint32_t>((first + b) % info.tiles_x());
            const std::uint32_t ty = static_cast<std::uint32_t>((first + b) / info.tiles_x());
            const std::vector<std::uint8_t> raw = produce(tx, ty);
            if (raw.size() != info.tile_bytes(tx, ty)) throw std::invalid_argument("SpaxWriter: tile of the wrong size for " + info.name);
            ChunkEntry& c = batch[b].entry;
            c = ChunkEntry{};
            c.raw = raw.size();
            c.filter = element > 1 ? 1 : 0;
            c.element = static_cast<std::uint8_t>(element);
            const std::vector<std::uint8_t> filtered = element > 1 ? shuffle(raw, element) : raw;
            std::vector<std::uint8_t>& stored = batch[b].bytes;
            stored.resize(ZSTD_compressBound(filtered.size()));
            const std::size_t n = ZSTD_compress(stored.data(), stored.size(), filtered.data(), filtered.size(), level_);
            if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
            stored.resize(n);
            c.stored = n;
            c.digest = sha256(stored);
          }
        },
        threads);
    for (std::size_t b = 0; b < count; ++b) {
      ChunkEntry c = batch[b].entry;
      c.offset = position_;
      write_all(fd_, batch[b].bytes.data(), batch[b].bytes.size(), path_);
      position_ += c.stored;
      info.chunks.push_back(static_cast<std::uint32_t>(chunks_.size()));
      chunks_.push_back(c);
    }
  }
  maps_.push_back(std::move(info));
}

void SpaxWriter::finish(const std::string& manifest) {
  std::uint8_t header[kHeaderSize] = {};
  std::memcpy(header, kMagic, 8);
  put_u16(header + 8, kSpaxMajor);
  put_u16(header + 10, kSpaxMinor);
  put_u64(header + 16, position_);
  put_u64(header + 24, manifest.size());
  write_all(fd_, manifest.data(), manifest.size(), path_);
  position_ += manifest.size();
  put_u64(header + 32, position_);
  put_u64(header + 40, chunks_.size());
  std::vector<std::uint8_t> table;
  for (const ChunkEntry& c : chunks_) {
    const auto e = encode_entry(c);
    table.insert(table.end(), e.begin(), e.end());
  }
  write_all(fd_, table.data(), table.size(), path_);
  const Sha256Digest m = sha256({reinterpret_cast<const std::uint8_t*>(manifest.data()), manifest.size()});
  std::memcpy(header + 48, m.data(), 8);
  Sha256 h;
  h.update({header, 56});
  h.update(table);
  const Sha256Digest t = h.finish();
  std::memcpy(header + 56, t.data(), 8);
  if (::pwrite(fd_, header, kHeaderSize, 0) != static_cast<ssize_t>(kHeaderSize)) throw InputError(path_.string() + ": write failed");
  if (::close(fd_) != 0) throw InputError(path_.string() + ": close failed");
  fd_ = -1;
  output_.commit();
}

// ---------------------------------------------------------------------------- reader

void SpaxReader::read_at(std::uint64_t offset, void* data, std::uint64_t size, const std::string& what) const {
  if (offset > size_ || size > size_ - offset)
    throw InputError(source_ + ": " + what + " at bytes " + std::to_string(offset) + ".." + std::to_string(offset + size) +
                     " lies beyond the end of the file (" + std::to_string(size_) + " bytes): the file is truncated or damaged");
  auto* p = static_cast<std::uint8_t*>(data);
  while (size > 0) {
    const ssize_t n = ::pread(fd_, p, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(source_ + ": read failed at byte " + std::to_string(offset));
    p += n, offset += static_cast<std::uint64_t>(n), size -= static_cast<std::uint64_t>(n);
  }
}

SpaxReader::SpaxReader(const std::filesystem::path& path) : source_(path.string()) {
  fd_ = ::open(path.c_str(), O_RDONLY);
  if (fd_ < 0) throw InputError(source_ + ": cannot open: " + std::strerror(errno));
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  if (end < 0) throw InputError(source_ + ": cannot tell its size");
  size_ = static_cast<std::uint64_t>(end);
  if (size_ < kHeaderSize)
    throw InputError(source_ + ": " + std::to_string(size_) + " bytes is shorter than the 64-byte .spax header: truncated or not a .spax file");
  std::uint8_t header[kHeaderSize];
  read_at(0, header, kHeaderSize, "header");
  if (std::memcmp(header, kMagic, 8) != 0) throw InputError(source_ + ": not a .spax file (bad magic number in the header)");
  major_ = get_u16(header + 8);
  minor_ = get_u16(header + 10);
  if (major_ != kSpaxMajor)
    throw InputError(source_ + ": format version " + std::to_string(major_) + "." + std::to_string(minor_) +
                     " is not one this spax reads (it reads " + std::to_string(kSpaxMajor) + ".x)");
  const std::uint64_t manifest_offset = get_u64(header + 16), manifest_size = get_u64(header + 24);
  const std::uint64_t table_offset = get_u64(header + 32), count = get_u64(header + 40);
  if (count > size_ / kEntrySize) throw InputError(source_ + ": header: chunk count " + std::to_string(count) + " cannot fit in the file");
  std::vector<std::uint8_t> table(count * kEntrySize);
  read_at(table_offset, table.data(), table.size(), "chunk table");
  Sha256 h;
  h.update({header, 56});
  h.update(table);
  if (std::memcmp(h.finish().data(), header + 56, 8) != 0)
    throw InputError(source_ + ": header or chunk table checksum mismatch: the file is damaged");
  if (manifest_size > (std::uint64_t(64) << 20)) throw InputError(source_ + ": header: manifest size " + std::to_string(manifest_size) + " is implausible");
  manifest_.resize(manifest_size);
  read_at(manifest_offset, manifest_.data(), manifest_size, "manifest");
  if (std::memcmp(sha256({reinterpret_cast<const std::uint8_t*>(manifest_.data()), manifest_.size()}).data(), header + 48, 8) != 0)
    throw InputError(source_ + ": manifest checksum mismatch: the file is damaged");

  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint8_t* e = &table[i * kEntrySize];
    ChunkEntry c;
    c.offset = get_u64(e), c.stored = get_u64(e + 8), c.raw = get_u64(e + 16);
    c.codec = e[24], c.filter = e[25], c.element = e[26];
    std::memcpy(c.digest.data(), e + 32, 32);
    const std::string what = source_ + ": chunk " + std::to_string(i) + ": ";
    if (c.offset < kHeaderSize || c.offset > manifest_offset || c.stored > manifest_offset - c.offset)
      throw InputError(what + "bytes " + std::to_string(c.offset) + "+" + std::to_string(c.stored) + " lie outside the chunk area");
    if (c.codec > 1 || c.filter > 1 || !(c.element == 1 || c.element == 2 || c.element == 4))
      throw InputError(what + "unknown codec " + std::to_string(c.codec) + " or filter " + std::to_string(c.filter));
    if (c.raw > kMaxTileBytes) throw InputError(what + "raw size " + std::to_string(c.raw) + " exceeds the 256 MiB limit of a tile");
    chunks_.push_back(c);
  }

  root_ = parse_xml(manifest_, source_ + " (manifest)");
  if (root_.name != "spax") throw InputError(source_ + ": manifest root is <" + root_.name + ">, expected <spax>");
  const XmlNode* material = root_.child("material");
  if (!material) throw InputError(source_ + ": manifest has no <material>");
  for (const XmlNode* m : material->children_named("map")) {
    MapInfo info;
    const std::string where = source_ + ": manifest line " + std::to_string(m->line) + ": <map>: ";
    if (const std::string* n = m->attribute("name")) info.name = *n;
    else throw InputError(where + "no name");
    if (const std::string* meaning = m->attribute("meaning")) info.meaning = *meaning;
    const std::string* dtype = m->attribute("dtype");
    if (!dtype || !dtype_by_name(*dtype, info.dtype)) throw InputError(where + "'" + info.name + "': unknown dtype");
    if (!parse_u32(m->attribute("width"), info.width) || !parse_u32(m->attribute("height"), info.height) ||
        !parse_u32(m->attribute("channels"), info.channels) || !parse_u32(m->attribute("tile"), info.tile) || info.width == 0 ||
        info.height == 0 || info.width > kMaxSide || info.height > kMaxSide || info.channels == 0 || info.channels > kMaxChannels ||
        info.tile == 0 || info.tile > kMaxSide)
      throw InputError(where + "'" + info.name + "': width, height, channels and tile must be whole numbers within limits");
    if (find_map(info.name)) throw InputError(where + "map '" + info.name + "' appears twice");
    info.chunks.assign(std::size_t(info.tiles_x()) * info.tiles_y(), UINT32_MAX);
    for (const XmlNode* t : m->children_named("tile")) {
      std::uint32_t tx, ty, chunk;
      if (!parse_u32(t->attribute("x"), tx) || !parse_u32(t->attribute("y"), ty) || !parse_u32(t->attribute("chunk"), chunk) ||
          tx >= info.tiles_x() || ty >= info.tiles_y() || chunk >= chunks_.size())
        throw InputError(source_ + ": manifest line " + std::to_string(t->line) + ": <tile> of map '" + info.name +
                         "' has a bad x, y or chunk");
      if (chunks_[chunk].raw != info.tile_bytes(tx, ty))
        throw InputError(source_ + ": chunk " + std::to_string(chunk) + " holds " + std::to_string(chunks_[chunk].raw) +
                         " bytes but tile " + std::to_string(tx) + "," + std::to_string(ty) + " of map '" + info.name + "' needs " +
                         std::to_string(info.tile_bytes(tx, ty)));
      info.chunks[ty * info.tiles_x() + tx] = chunk;
    }
    for (std::uint32_t c : info.chunks)
      if (c == UINT32_MAX) throw InputError(where + "map '" + info.name + "' is missing tiles");
    maps_.push_back(std::move(info));
  }
}

SpaxReader::~SpaxReader() {
  if (fd_ >= 0) ::close(fd_);
}

const MapInfo* SpaxReader::find_map(std::string_view name) const {
  for (const MapInfo& m : maps_)
    if (m.name == name) return &m;
  return nullptr;
}

const MapInfo& SpaxReader::map(std::string_view name) const {
  if (const MapInfo* m = find_map(name)) return *m;
  throw InputError(source_ + ": no map named '" + std::string(name) + "'");
}

std::string SpaxReader::where(const MapInfo& map, std::uint32_t tx, std::uint32_t ty) const {
  return source_ + ": chunk " + std::to_string(map.chunks[ty * map.tiles_x() + tx]) + " (map " + map.name + ", tile " +
         std::to_string(tx) + "," + std::to_string(ty) + "): ";
}

bool SpaxReader::chunk_intact(std::uint32_t chunk) const {
  const ChunkEntry& c = chunks_.at(chunk);
  std::vector<std::uint8_t> stored(c.stored);
  read_at(c.offset, stored.data(), c.stored, "chunk " + std::to_string(chunk));
  return sha256(stored) == c.digest;
}

void SpaxReader::decode_tile(const MapInfo& map, std::uint32_t tx, std::uint32_t ty, Scratch& s) const {
  const ChunkEntry& c = chunks_[map.chunks[ty * map.tiles_x() + tx]];
  s.stored.resize(c.stored);
  read_at(c.offset, s.stored.data(), c.stored, "chunk");
  if (sha256(s.stored) != c.digest) throw InputError(where(map, tx, ty) + "checksum mismatch: the file is damaged");
  std::vector<std::uint8_t>& decoded = c.filter == 1 ? s.decoded : s.raw;
  decoded.resize(c.raw);
  if (c.codec == 0) {
    if (c.stored != c.raw) throw InputError(where(map, tx, ty) + "stored and raw sizes differ for an uncompressed chunk");
    std::memcpy(decoded.data(), s.stored.data(), c.raw);
  } else {
    const unsigned long long declared = ZSTD_getFrameContentSize(s.stored.data(), s.stored.size());
    if (declared == ZSTD_CONTENTSIZE_ERROR || (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != c.raw))
      throw InputError(where(map, tx, ty) + "not a Zstandard frame of the declared size");
    // The output buffer is exactly the declared raw size: decompression cannot run past it.
    const std::size_t n = ZSTD_decompress(decoded.data(), decoded.size(), s.stored.data(), s.stored.size());
    if (ZSTD_isError(n) || n != c.raw)
      throw InputError(where(map, tx, ty) + "decompression failed" + (ZSTD_isError(n) ? std::string(": ") + ZSTD_getErrorName(n) : ""));
  }
  if (c.filter == 1) {
    if (c.raw % c.element) throw InputError(where(map, tx, ty) + "size is not a multiple of the element size");
    s.raw.resize(c.raw);
    const std::size_t count = c.raw / c.element;
    for (std::size_t b = 0; b < c.element; ++b) {
      const std::uint8_t* in = decoded.data() + b * count;
      std::uint8_t* out = s.raw.data() + b;
      for (std::size_t i = 0; i < count; ++i) out[i * c.element] = in[i];
    }
  }
}

std::vector<std::uint8_t> SpaxReader::read_tile(const MapInfo& map, std::uint32_t tx, std::uint32_t ty) const {
  Scratch s;
  decode_tile(map, tx, ty, s);
  return std::move(s.raw);
}

void SpaxReader::read_tiles(const MapInfo& map, const TileVisitor& visit, unsigned threads) const {
  const std::size_t tiles = std::size_t(map.tiles_x()) * map.tiles_y();
  parallel_for(
      tiles,
      [&](std::size_t begin, std::size_t end) {
        Scratch s;
        for (std::size_t t = begin; t < end; ++t) {
          const std::uint32_t tx = static_cast<std::uint32_t>(t % map.tiles_x()), ty = static_cast<std::uint32_t>(t / map.tiles_x());
          decode_tile(map, tx, ty, s);
          visit(tx, ty, s.raw);
        }
      },
      threads ? threads : default_thread_count());
}

std::vector<std::uint8_t> SpaxReader::read_map(const MapInfo& map) const {
  const std::size_t pixel = std::size_t(map.channels) * dtype_size(map.dtype);
  if (std::uint64_t(map.width) * map.height * pixel > kMaxMapBytes)
    throw InputError(source_ + ": map '" + map.name + "' is larger than 16 GiB; read it tile by tile");
  std::vector<std::uint8_t> out(std::size_t(map.width) * map.height * pixel);
  read_tiles(map, [&](std::uint32_t tx, std::uint32_t ty, std::span<const std::uint8_t> tile) {
    const std::size_t tw = map.tile_width(tx), th = map.tile_height(ty);
    for (std::size_t y = 0; y < th; ++y)
      std::memcpy(&out[((ty * std::size_t(map.tile) + y) * map.width + tx * std::size_t(map.tile)) * pixel], &tile[y * tw * pixel], tw * pixel);
  });
  return out;
}

}  // namespace spax
