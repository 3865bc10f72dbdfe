#include "render/surface/mesh_repair.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Geometry>

namespace spax {

namespace {

// The vertex each one was merged into (union-find with path halving).
std::uint32_t merged(std::vector<std::uint32_t>& parent, std::uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// Vertices no face uses removed, the rest renumbered in order.
void remove_unused_vertices(TriangleMesh& mesh) {
  std::vector<std::uint32_t> index(mesh.positions.size(), UINT32_MAX);
  for (const auto& t : mesh.faces)
    for (std::uint32_t v : t) index[v] = 0;
  std::uint32_t next = 0;
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] == 0) {
      index[v] = next;
      auto move = [&](auto& attribute) {
        if (!attribute.empty()) attribute[next] = attribute[v];
      };
      move(mesh.positions), move(mesh.normals), move(mesh.tangents), move(mesh.uvs);
      ++next;
    }
  for (auto* attribute : {&mesh.positions, &mesh.normals, &mesh.tangents}) if (!attribute->empty()) attribute->resize(next);
  if (!mesh.uvs.empty()) mesh.uvs.resize(next);
  for (auto& t : mesh.faces)
    for (std::uint32_t& v : t) v = index[v];
}

}  // namespace

std::size_t collapse_degenerate_faces(TriangleMesh& mesh) {
  const TriangleMesh::Box box = mesh.bounds();
  const double diagonal2 = (box.high - box.low).squaredNorm();
  std::vector<std::uint32_t> parent(mesh.positions.size());
  for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  auto resolve = [&](std::array<std::uint32_t, 3>& t) {
    for (std::uint32_t& v : t) v = merged(parent, v);
  };
  // A collapse can make a neighbour degenerate: repeat until a pass changes nothing.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      auto& t = mesh.faces[f];
      resolve(t);
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !degenerate_face(mesh, f, diagonal2)) continue;
      int shortest = 0;
      double best = INFINITY;
      for (int k = 0; k < 3; ++k) {
        const double length = (mesh.positions[t[k]] - mesh.positions[t[(k + 1) % 3]]).squaredNorm();
        if (length < best) best = length, shortest = k;
      }
      const std::uint32_t a = t[shortest], b = t[(shortest + 1) % 3];
      parent[std::max(a, b)] = std::min(a, b);
      changed = true;
    }
  }
  // Faces that repeat a vertex vanish; two faces on the same vertices are a fold: both go.
  // Keyed by the sorted triple itself (a hash of it could make two faces one).
  struct TripleHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& t) const {
      return std::hash<std::uint64_t>()((std::uint64_t{t[0]} << 32 | t[1]) * 0x9E3779B97F4A7C15ull ^ t[2]);
    }
  };
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, TripleHash> uses;  // sorted triple → faces on it
  auto key = [](std::array<std::uint32_t, 3> t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  auto repeats = [](const std::array<std::uint32_t, 3>& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; };
  for (auto& t : mesh.faces)
    if (!repeats(t)) ++uses[key(t)];
  std::size_t kept = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    if (repeats(t) || uses[key(t)] != 1) continue;
    mesh.faces[kept] = t;
    if (!mesh.face_region.empty()) mesh.face_region[kept] = mesh.face_region[f];
    ++kept;
  }
  const std::size_t dropped = mesh.faces.size() - kept;
  mesh.faces.resize(kept);
  if (!mesh.face_region.empty()) mesh.face_region.resize(kept);
  remove_unused_vertices(mesh);
  return dropped;
}

std::size_t split_non_manifold(TriangleMesh& mesh) {
  constexpr std::uint32_t kNone = UINT32_MAX;
  // Across each face's edge k (corner k to k+1): the face on the other side of the sheet.
  std::vector<std::array<std::uint32_t, 3>> across(mesh.faces.size(), {kNone, kNone, kNone});
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edges;  // sorted (a, b) → 3·face + k
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint64_t a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      edges[std::min(a, b) << 32 | std::max(a, b)].push_back(3 * f + k);
    }
  auto forward = [&](std::uint32_t side) { return mesh.faces[side / 3][side % 3] < mesh.faces[side / 3][(side % 3 + 1) % 3]; };
  for (auto& [edge, sides] : edges) {
    if (sides.size() == 2) {
      across[sides[0] / 3][sides[0] % 3] = sides[1] / 3, across[sides[1] / 3][sides[1] % 3] = sides[0] / 3;
      continue;
    }
    if (sides.size() < 4 || sides.size() % 2) continue;  // a boundary, or sheets that cannot pair: left open
    // The faces in the order they turn about the edge; neighbours in that order with opposite
    // directions along it are the two sides of one sheet.
    const Vec3 a = mesh.positions[edge >> 32].cast<double>(), d = (mesh.positions[edge & 0xFFFFFFFFu].cast<double>() - a).normalized();
    const Vec3 u = d.unitOrthogonal(), w = d.cross(u);
    std::vector<std::pair<double, std::uint32_t>> turn;
    for (std::uint32_t side : sides) {
      const Vec3 wing = mesh.positions[mesh.faces[side / 3][(side % 3 + 2) % 3]].cast<double>() - a;
      turn.emplace_back(std::atan2(wing.dot(w), wing.dot(u)), side);
    }
    std::sort(turn.begin(), turn.end());
    const std::size_t m = turn.size();
    for (std::size_t start = 0; start < 2; ++start) {
      bool alternate = true;
      for (std::size_t i = 0; i < m; i += 2) alternate = alternate && forward(turn[(start + i) % m].second) != forward(turn[(start + i + 1) % m].second);
      if (!alternate) continue;
      for (std::size_t i = 0; i < m; i += 2) {
        const std::uint32_t p = turn[(start + i) % m].second, q = turn[(start + i + 1) % m].second;
        across[p / 3][p % 3] = q / 3, across[q / 3][q % 3] = p / 3;
      }
      break;
    }
  }
  // Each vertex's faces, joined across the edges at the vertex: one fan keeps it, others copy it.
  std::vector<std::vector<std::uint32_t>> corners(mesh.positions.size());  // 3·face + k
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t k = 0; k < 3; ++k) corners[mesh.faces[f][k]].push_back(3 * f + k);
  std::size_t copies = 0;
  const std::size_t original = mesh.positions.size();
  for (std::uint32_t v = 0; v < original; ++v) {
    const auto& around = corners[v];
    if (around.size() < 2) continue;
    std::unordered_map<std::uint32_t, std::size_t> slot;  // face → its place in `around`
    for (std::size_t i = 0; i < around.size(); ++i) slot[around[i] / 3] = i;
    std::vector<std::size_t> fan(around.size(), SIZE_MAX);
    std::size_t fans = 0;
    for (std::size_t i = 0; i < around.size(); ++i) {
      if (fan[i] != SIZE_MAX) continue;
      std::vector<std::size_t> stack{i};
      fan[i] = fans;
      while (!stack.empty()) {
        const std::uint32_t corner = around[stack.back()];
        stack.pop_back();
        const std::uint32_t f = corner / 3, k = corner % 3;
        for (std::uint32_t g : {across[f][k], across[f][(k + 2) % 3]}) {  // the two edges at v
          auto it = g == kNone ? slot.end() : slot.find(g);
          if (it != slot.end() && fan[it->second] == SIZE_MAX) fan[it->second] = fans, stack.push_back(it->second);
        }
      }
      ++fans;
    }
    for (std::size_t copy = 1; copy < fans; ++copy) {
      const auto index = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.push_back(mesh.positions[v]);
      if (!mesh.normals.empty()) mesh.normals.push_back(mesh.normals[v]);
      if (!mesh.tangents.empty()) mesh.tangents.push_back(mesh.tangents[v]);
      if (!mesh.uvs.empty()) mesh.uvs.push_back(mesh.uvs[v]);
      for (std::size_t i = 0; i < around.size(); ++i)
        if (fan[i] == copy) mesh.faces[around[i] / 3][around[i] % 3] = index;
      ++copies;
    }
  }
  return copies;
}

}  // namespace spax
