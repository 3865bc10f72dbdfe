#include "formats/base/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "formats/base/output_path.hpp"
#include "spectral/error.hpp"

namespace spax {

AtomicOutput::AtomicOutput(const std::filesystem::path& target) : target_(target) {
  create_parent_folders(target);
  const std::filesystem::path dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  temporary_ = (dir / std::string(".").append(target.filename().string()).append(".tmp-XXXXXX")).string();
  const int fd = mkstemp(temporary_.data());
  if (fd < 0) throw InputError(target.string() + ": cannot create a file there: " + std::strerror(errno));
  ::fchmod(fd, 0644);
  ::close(fd);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicOutput::commit() {
  const int fd = ::open(temporary_.c_str(), O_RDONLY);
  const bool synced = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  if (!synced) throw InputError(target_.string() + ": fsync failed: " + std::strerror(errno));
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw InputError(target_.string() + ": cannot rename into place: " + std::strerror(errno));
  committed_ = true;
}

AtomicFolder::AtomicFolder(const std::filesystem::path& target) : target_(target) {
  std::error_code ec;
  if (std::filesystem::exists(target, ec)) throw InputError(target.string() + ": already exists; choose a new folder");
  create_parent_folders(target);
  const std::filesystem::path dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  std::string name = (dir / std::string(".").append(target.filename().string()).append(".tmp-XXXXXX")).string();
  if (!mkdtemp(name.data())) throw InputError(target.string() + ": cannot create a folder there: " + std::strerror(errno));
  temporary_ = name;
  std::filesystem::permissions(temporary_, std::filesystem::perms(0755), ec);  // mkdtemp makes it 0700
}

AtomicFolder::~AtomicFolder() {
  std::error_code ec;
  if (!committed_) std::filesystem::remove_all(temporary_, ec);
}

void AtomicFolder::commit() {
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw InputError(target_.string() + ": cannot rename the folder into place: " + std::strerror(errno));
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicOutput out(path);
  const int fd = ::open(out.temporary().c_str(), O_WRONLY | O_TRUNC);
  if (fd < 0) throw InputError(path.string() + ": cannot open for writing: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int saved = errno;
      ::close(fd);
      throw InputError(path.string() + ": write failed: " + std::strerror(saved));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw InputError(path.string() + ": close failed: " + std::strerror(errno));
  out.commit();
}

}  // namespace spax
