#include "formats/geometry/grid_mesh.hpp"

#include <cstring>

namespace spax {

GridMesh grid_mesh(const Heightfield& hf, bool v_down) {
  const std::size_t w = hf.width(), h = hf.height(), n = w * h;
  GridMesh m;
  m.vertices = n;
  m.positions.resize(3 * n), m.normals.resize(3 * n), m.tangents.resize(4 * n), m.uvs.resize(2 * n);
  constexpr double kMetresPerMm = 1e-3;
  for (std::size_t j = 0; j < h; ++j)
    for (std::size_t i = 0; i < w; ++i) {
      const std::size_t t = j * w + i;
      const Vec3 p(static_cast<double>(i) * hf.pitch() - 0.5 * hf.extent_x(), static_cast<double>(j) * hf.pitch() - 0.5 * hf.extent_y(), hf.at(i, j));
      const LocalFrame frame = LocalFrame::from_normal(hf.sample_normal(i, j));
      for (int c = 0; c < 3; ++c)
        m.positions[3 * t + c] = static_cast<float>(p[c] * kMetresPerMm), m.normals[3 * t + c] = static_cast<float>(frame.normal[c]),
        m.tangents[4 * t + c] = static_cast<float>(frame.tangent[c]);
      m.tangents[4 * t + 3] = 1;
      const double v = (static_cast<double>(j) + 0.5) / static_cast<double>(h);
      m.uvs[2 * t] = static_cast<float>((static_cast<double>(i) + 0.5) / static_cast<double>(w)), m.uvs[2 * t + 1] = static_cast<float>(v_down ? 1 - v : v);
    }
  m.indices.reserve(6 * (w - 1) * (h - 1));
  for (std::size_t j = 0; j + 1 < h; ++j)
    for (std::size_t i = 0; i + 1 < w; ++i) {
      const auto a = static_cast<std::uint32_t>(j * w + i), b = a + 1, c = static_cast<std::uint32_t>(a + w), d = c + 1;
      for (std::uint32_t k : {a, b, d, a, d, c}) m.indices.push_back(k);  // counter-clockwise seen from +z
    }
  return m;
}

GridMesh object_grid_mesh(const TriangleMesh& mesh, std::size_t width, std::size_t height, bool v_down) {
  const std::size_t n = mesh.positions.size();
  GridMesh m;
  m.vertices = n;
  m.positions.resize(3 * n), m.normals.resize(3 * n), m.tangents.resize(4 * n), m.uvs.resize(2 * n);
  constexpr double kMetresPerMm = 1e-3;
  for (std::size_t v = 0; v < n; ++v) {
    const LocalFrame frame = LocalFrame::from_normal(mesh.normals[v].cast<double>().normalized(), mesh.tangents[v].cast<double>());
    for (int c = 0; c < 3; ++c)
      m.positions[3 * v + c] = static_cast<float>(mesh.positions[v][c] * kMetresPerMm), m.normals[3 * v + c] = static_cast<float>(frame.normal[c]),
      m.tangents[4 * v + c] = static_cast<float>(frame.tangent[c]);
    m.tangents[4 * v + 3] = 1;
    const double x = mesh.uvs[v].x() * static_cast<double>(width - 1), y = mesh.uvs[v].y() * static_cast<double>(height - 1);
    const double up = (y + 0.5) / static_cast<double>(height);
    m.uvs[2 * v] = static_cast<float>((x + 0.5) / static_cast<double>(width)), m.uvs[2 * v + 1] = static_cast<float>(v_down ? 1 - up : up);
  }
  m.indices.reserve(3 * mesh.faces.size());
  for (const auto& f : mesh.faces) m.indices.insert(m.indices.end(), f.begin(), f.end());
  return m;
}

std::string grid_mesh_ply(const GridMesh& m, const std::string& comment) {
  const std::size_t faces = m.indices.size() / 3;
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment " + comment + "\nelement vertex " + std::to_string(m.vertices) +
                    "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                    "property float u\nproperty float v\nelement face " + std::to_string(faces) + "\nproperty list uchar uint vertex_indices\nend_header\n";
  std::size_t at = out.size();
  out.resize(at + m.vertices * 32 + faces * 13);
  for (std::size_t v = 0; v < m.vertices; ++v) {
    const float row[8] = {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2], m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2],
                          m.uvs[2 * v], m.uvs[2 * v + 1]};
    std::memcpy(out.data() + at, row, 32), at += 32;  // x86 and ARM are little-endian
  }
  for (std::size_t f = 0; f < faces; ++f) {
    out[at] = 3;
    std::memcpy(out.data() + at + 1, &m.indices[3 * f], 12), at += 13;
  }
  return out;
}

}  // namespace spax
