#include "cli/scan/fit_checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "formats/base/atomic_file.hpp"
#include "spectral/bytes.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

constexpr char kMagic[] = "SPAXFIT3";  // 2: with each texel's seed (cluster); 3: and its lobe colour

}  // namespace

FitCheckpointFolder::FitCheckpointFolder(std::filesystem::path folder, std::string key) : folder_(std::move(folder)), key_(std::move(key)) {}

std::filesystem::path FitCheckpointFolder::file_of(std::size_t tile) const { return folder_ / ("tile" + std::to_string(tile) + ".bin"); }

bool FitCheckpointFolder::has_key(const std::string& bytes, std::size_t& pos) const {
  pos = std::strlen(kMagic);
  std::uint64_t key_size = 0;
  if (bytes.compare(0, pos, kMagic) != 0 || !get(bytes, pos, key_size) || key_size != key_.size() || bytes.compare(pos, key_size, key_) != 0) return false;
  pos += key_size;
  return true;
}

bool FitCheckpointFolder::saved(std::size_t tile) const {
  std::ifstream file(file_of(tile), std::ios::binary);
  std::string head(std::strlen(kMagic) + sizeof(std::uint64_t) + key_.size(), '\0');
  if (!file.read(head.data(), static_cast<std::streamsize>(head.size()))) return false;
  std::size_t pos = 0;
  return has_key(head, pos);
}

bool FitCheckpointFolder::claim(std::size_t tile, const std::string& run) {
  std::filesystem::create_directories(folder_);
  const std::filesystem::path file = folder_ / ("claim-" + run + "-" + std::to_string(tile));
  const int fd = ::open(file.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw InputError(file.string() + ": cannot create the tile's claim (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  return true;
}

std::size_t FitCheckpointFolder::claims(const std::string& run) const {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder_, ec)) n += entry.path().filename().string().starts_with("claim-" + run + "-");
  return n;
}

FitCheckpoint FitCheckpointFolder::callbacks() {
  FitCheckpoint c;
  auto file_of = [this](std::size_t tile) { return this->file_of(tile); };
  c.save = [this, file_of](std::size_t tile, const SvbrdfFitResult& s) {
    std::filesystem::create_directories(folder_);
    std::string out(kMagic);
    put(out, static_cast<std::uint64_t>(key_.size()));
    out += key_;
    for (std::size_t v : {tile, s.width, s.height, s.bands}) put(out, static_cast<std::uint64_t>(v));
    for (const WardShape& w : s.shape) {
      out.append(reinterpret_cast<const char*>(w.frame.data()), 9 * sizeof(double));
      put(out, w.alpha_x), put(out, w.alpha_y), put(out, w.f0);
    }
    put_all(out, s.kd), put_all(out, s.ks), put_all(out, s.rel_rms), put_all(out, s.iterations), put_all(out, s.flag), put_all(out, s.cluster), put_all(out, s.lobe);
    write_file_atomically(file_of(tile), out);
  };
  c.load = [this, file_of](std::size_t tile, SvbrdfFitResult& s) {
    std::ifstream file(file_of(tile), std::ios::binary);
    if (!file) return false;
    std::stringstream buffer;
    buffer << file.rdbuf();
    const std::string in = buffer.str();
    mismatched_.insert(tile);  // until it reads back whole
    std::size_t pos = 0;
    std::uint64_t saved_tile = 0, width = 0, height = 0, bands = 0;
    if (!has_key(in, pos)) return false;
    if (!get(in, pos, saved_tile) || !get(in, pos, width) || !get(in, pos, height) || !get(in, pos, bands) || saved_tile != tile) return false;
    const std::size_t n = width * height;
    if (n > (std::size_t(1) << 32) || bands > 4096) return false;
    s.width = width, s.height = height, s.bands = bands, s.shape.resize(n);
    for (WardShape& w : s.shape) {
      std::vector<double> frame;
      if (!get_all(in, pos, frame, 9) || !get(in, pos, w.alpha_x) || !get(in, pos, w.alpha_y) || !get(in, pos, w.f0)) return false;
      std::memcpy(w.frame.data(), frame.data(), 9 * sizeof(double));
    }
    if (!get_all(in, pos, s.kd, n * bands) || !get_all(in, pos, s.ks, n * bands) || !get_all(in, pos, s.rel_rms, n) || !get_all(in, pos, s.iterations, n) ||
        !get_all(in, pos, s.flag, n) || !get_all(in, pos, s.cluster, n) || !get_all(in, pos, s.lobe, n) || pos != in.size())
      return false;
    mismatched_.erase(tile), ++loaded_;
    return true;
  };
  return c;
}

void FitCheckpointFolder::remove() {
  std::error_code ec;
  std::filesystem::remove_all(folder_, ec);
}

}  // namespace spax::cli
