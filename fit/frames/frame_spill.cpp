#include "fit/frames/frame_spill.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "spectral/error.hpp"

namespace spax {
namespace {

void write_all(int fd, const void* data, std::size_t bytes, std::uint64_t at, const std::string& where) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pwrite(fd, p, bytes, static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(where + ": cannot write the calibrated frames' scratch file: " + std::strerror(errno));
    p += n, bytes -= static_cast<std::size_t>(n), at += static_cast<std::uint64_t>(n);
  }
}

void read_all(int fd, void* data, std::size_t bytes, std::uint64_t at) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pread(fd, p, bytes, static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("reading back the calibrated frames' scratch file: ") + (n == 0 ? "it is shorter than written" : std::strerror(errno)));
    p += n, bytes -= static_cast<std::size_t>(n), at += static_cast<std::uint64_t>(n);
  }
}

}  // namespace

FrameSpill::FrameSpill(const std::filesystem::path& folder) : folder_(folder.string()) {
  std::string path = (folder / ".spax-frames-XXXXXX").string();
  fd_ = ::mkstemp(path.data());
  if (fd_ < 0) throw InputError(folder_ + ": cannot make a scratch file for the calibrated frames there: " + std::strerror(errno));
  ::unlink(path.c_str());  // the open descriptor keeps it until the scan ends
}

FrameSpill::~FrameSpill() {
  if (fd_ >= 0) ::close(fd_);
}

std::uint64_t FrameSpill::write(const std::vector<float>& value, const std::vector<float>& variance, const std::vector<std::uint8_t>& flags) {
  const std::uint64_t at = end_;
  write_all(fd_, value.data(), value.size() * sizeof(float), end_, folder_), end_ += value.size() * sizeof(float);
  write_all(fd_, variance.data(), variance.size() * sizeof(float), end_, folder_), end_ += variance.size() * sizeof(float);
  write_all(fd_, flags.data(), flags.size(), end_, folder_), end_ += flags.size();
  return at;
}

void FrameSpill::read(std::uint64_t at, std::size_t pixels, float scale, std::vector<float>& value, std::vector<float>& variance, std::vector<std::uint8_t>& flags) const {
  value.resize(pixels), variance.resize(pixels), flags.resize(pixels);
  read_all(fd_, value.data(), pixels * sizeof(float), at);
  read_all(fd_, variance.data(), pixels * sizeof(float), at + pixels * sizeof(float));
  read_all(fd_, flags.data(), pixels, at + 2 * pixels * sizeof(float));
  if (scale != 1.0f)
    for (std::size_t p = 0; p < pixels; ++p) value[p] *= scale, variance[p] *= scale * scale;
}

}  // namespace spax
