#include "formats/geometry/ply.hpp"

#include <cstring>

#include "formats/base/text_lines.hpp"
#include "spectral/error.hpp"

namespace spax {

std::string ply_bytes(const std::vector<PlyPoint>& points, const std::string& comment) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment " + comment + "\nelement vertex " + std::to_string(points.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nproperty float quality\nend_header\n";
  const std::size_t start = out.size();
  out.resize(start + points.size() * 16);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float v[4] = {points[i].position.x(), points[i].position.y(), points[i].position.z(), points[i].quality};
    std::memcpy(out.data() + start + 16 * i, v, 16);  // x86 and ARM are little-endian
  }
  return out;
}

std::vector<PlyPoint> read_ply(const std::filesystem::path& path) {
  const std::string bytes = detail::read_text_file(path);
  const std::size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\nformat binary_little_endian 1.0\n", 0) != 0 || end == std::string::npos)
    throw InputError(path.string() + ": not a binary little-endian PLY file");
  const std::string header = bytes.substr(0, end);
  const std::size_t at = header.find("element vertex ");
  if (at == std::string::npos || header.find("property float x\nproperty float y\nproperty float z\nproperty float quality\n") == std::string::npos)
    throw InputError(path.string() + ": PLY vertices are not float x, y, z, quality");
  const std::size_t count = std::stoul(header.substr(at + 15));
  const std::size_t start = end + 11;
  if (bytes.size() != start + 16 * count)
    throw InputError(path.string() + ": " + std::to_string(count) + " vertices declared but " + std::to_string(bytes.size() - start) + " bytes of data");
  std::vector<PlyPoint> points(count);
  for (std::size_t i = 0; i < count; ++i) {
    float v[4];
    std::memcpy(v, bytes.data() + start + 16 * i, 16);
    points[i] = {{v[0], v[1], v[2]}, v[3]};
  }
  return points;
}

}  // namespace spax
