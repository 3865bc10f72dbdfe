#include "formats/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "spectral/error.hpp"

namespace spax {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path target = path.empty() ? path : std::filesystem::absolute(path);
  std::string temporary = target.string() + ".tmp-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) throw InputError(path.string() + ": cannot create a file there: " + std::strerror(errno));
  auto fail = [&](const char* what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    throw InputError(path.string() + ": " + what + ": " + std::strerror(saved));
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("cannot set permissions");
  if (::fsync(fd) != 0) fail("fsync failed");
  if (::close(fd) != 0) {
    ::unlink(temporary.c_str());
    throw InputError(path.string() + ": close failed: " + std::strerror(errno));
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temporary.c_str());
    throw InputError(path.string() + ": cannot rename into place: " + std::strerror(saved));
  }
}

}  // namespace spax
