#include "spax_test_files.hpp"

#include <cstring>

#include "formats/base/sha256.hpp"

namespace spax::test {
namespace {
std::uint64_t u64_at(const std::vector<std::uint8_t>& file, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, &file[at], 8);
  return v;
}
}  // namespace

std::string manifest_of(const std::vector<std::uint8_t>& file) {
  const std::uint64_t off = u64_at(file, 16), size = u64_at(file, 24);
  return std::string(file.begin() + static_cast<long>(off), file.begin() + static_cast<long>(off + size));
}

std::vector<std::uint8_t> with_manifest(const std::vector<std::uint8_t>& file, const std::string& manifest, std::uint16_t major,
                                        std::uint16_t minor) {
  const std::uint64_t m_off = u64_at(file, 16), t_off = u64_at(file, 32), count = u64_at(file, 40);
  std::vector<std::uint8_t> out(file.begin(), file.begin() + static_cast<long>(m_off));
  out.insert(out.end(), manifest.begin(), manifest.end());
  const std::uint64_t new_t_off = out.size(), new_size = manifest.size();
  out.insert(out.end(), file.begin() + static_cast<long>(t_off), file.begin() + static_cast<long>(t_off + 64 * count));
  std::memcpy(&out[8], &major, 2);
  std::memcpy(&out[10], &minor, 2);
  std::memcpy(&out[24], &new_size, 8);
  std::memcpy(&out[32], &new_t_off, 8);
  const Sha256Digest m = sha256({reinterpret_cast<const std::uint8_t*>(manifest.data()), manifest.size()});
  std::memcpy(&out[48], m.data(), 8);
  Sha256 h;
  h.update({out.data(), 56});
  h.update({out.data() + new_t_off, 64 * count});
  const Sha256Digest t = h.finish();
  std::memcpy(&out[56], t.data(), 8);
  return out;
}

}  // namespace spax::test
