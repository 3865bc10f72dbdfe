#include "formats/geometry/mesh_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "spectral/error.hpp"

namespace spax {

MeshFile read_mesh(const std::filesystem::path& path, const MeshReadOptions& options) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name + ": no such mesh file");
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool gltf = extension == ".gltf" || extension == ".glb";

  Assimp::Importer importer;
  // Lines and points are dropped; nothing else is repaired: a degenerate or invalid face is an
  // error the user should see, not something to hide.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                                                     aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!scene) throw InputError(name + ": not a mesh assimp can read (" + importer.GetErrorString() + ")");

  MeshFile out;
  TriangleMesh& mesh = out.mesh;
  std::vector<int> region_of_material(scene->mNumMaterials, -1);
  bool all_normals = true, all_uvs = true;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    all_normals = all_normals && part->HasNormals();
    all_uvs = all_uvs && part->HasTextureCoords(0);
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size());
    int& region = region_of_material.at(part->mMaterialIndex);
    if (region < 0) {
      region = static_cast<int>(out.region_names.size());
      std::string material = scene->mMaterials[part->mMaterialIndex]->GetName().C_Str();
      if (material.empty() || material == "DefaultMaterial" || material == AI_DEFAULT_MATERIAL_NAME) material = "default";
      out.region_names.push_back(material);
    }
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.positions.emplace_back(p.x, p.y, p.z);
      if (all_normals) mesh.normals.emplace_back(part->mNormals[v].x, part->mNormals[v].y, part->mNormals[v].z);
      if (all_uvs) mesh.uvs.emplace_back(part->mTextureCoords[0][v].x, part->mTextureCoords[0][v].y);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= part->mNumVertices)
          throw InputError(name + ": face " + std::to_string(mesh.faces.size()) + " uses vertex " + std::to_string(face.mIndices[k]) + " of " +
                           std::to_string(part->mNumVertices));
      mesh.faces.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      mesh.face_region.push_back(static_cast<std::uint16_t>(region));
    }
  }
  if (mesh.faces.empty()) throw InputError(name + ": the file has no triangles");
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (!mesh.positions[v].allFinite()) throw InputError(name + ": vertex " + std::to_string(v) + " has a non-finite position");

  // Up axis to +z: (x, y, z) → (x, −z, y) turns +y into +z and keeps the handedness.
  const char up = options.up.value_or(gltf ? 'y' : 'z');
  if (up != 'y' && up != 'z') throw InputError(name + ": the up axis must be y or z");
  if (up == 'y') {
    for (auto* list : {&mesh.positions, &mesh.normals})
      for (Eigen::Vector3f& p : *list) p = Eigen::Vector3f(p.x(), -p.z(), p.y());
  }
  // A file's normals are kept when they are all finite unit vectors; otherwise computed.
  bool normals_ok = !mesh.normals.empty();
  for (Eigen::Vector3f& n : mesh.normals) {
    if (!n.allFinite() || !(n.norm() > 0.5f)) normals_ok = false;
    else n.normalize();
  }
  const TriangleMesh::Box raw = mesh.bounds();
  const double raw_size = (raw.high - raw.low).maxCoeff();
  double scale = options.mm_per_unit.value_or(gltf ? 1000.0 : 1.0);
  if (options.size_mm) {
    if (!(raw_size > 0)) throw InputError(name + ": the mesh has no extent to scale");
    scale = *options.size_mm / raw_size;
  }
  const double size = raw_size * scale;
  if (!(size >= 5 && size <= 2000))
    throw InputError(name + ": the mesh is " + format_number(size) + " mm across, outside 5–2000 mm; give its units (--mesh-units mm|cm|m|in) or its size (--mesh-size MM)");
  // Its base on z = 0, centred on the z axis (the turntable's).
  const Eigen::Vector3f shift = options.keep_placement ? Eigen::Vector3f::Zero()
                                                      : Eigen::Vector3f(static_cast<float>(-0.5 * (raw.low.x() + raw.high.x())),
                                                                        static_cast<float>(-0.5 * (raw.low.y() + raw.high.y())), static_cast<float>(-raw.low.z()));
  for (Eigen::Vector3f& p : mesh.positions) p = static_cast<float>(scale) * (p + shift);
  if (!normals_ok) mesh.normals.clear();
  validate_mesh(mesh, name, out.region_names.size());
  if (mesh.normals.empty()) compute_vertex_normals(mesh);
  return out;
}

std::string mesh_ply_bytes(const TriangleMesh& mesh, const std::string& comment, const std::vector<float>* quality) {
  if (quality && quality->size() != mesh.positions.size()) throw std::invalid_argument("mesh_ply_bytes: a quality per vertex");
  const bool uvs = !mesh.uvs.empty();
  const std::size_t floats = 6 + (uvs ? 2 : 0) + (quality ? 1 : 0), per_vertex = 4 * floats;
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment " + comment + "\nelement vertex " + std::to_string(mesh.positions.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\n" +
                    (uvs ? "property float s\nproperty float t\n" : "") + (quality ? "property float quality\n" : "") + "element face " +
                    std::to_string(mesh.faces.size()) + "\nproperty list uchar uint vertex_indices\nproperty ushort region\nend_header\n";
  std::size_t at = out.size();
  out.resize(at + mesh.positions.size() * per_vertex + mesh.faces.size() * 15);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Eigen::Vector3f n = mesh.normals.empty() ? Eigen::Vector3f::UnitZ() : mesh.normals[v];
    float values[9] = {mesh.positions[v].x(), mesh.positions[v].y(), mesh.positions[v].z(), n.x(), n.y(), n.z()};
    std::size_t k = 6;
    if (uvs) values[k++] = mesh.uvs[v].x(), values[k++] = mesh.uvs[v].y();
    if (quality) values[k++] = (*quality)[v];
    std::memcpy(out.data() + at, values, per_vertex);  // x86 and ARM are little-endian
    at += per_vertex;
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    out[at++] = 3;
    std::memcpy(out.data() + at, mesh.faces[f].data(), 12);
    at += 12;
    const std::uint16_t region = mesh.face_region.empty() ? 0 : mesh.face_region[f];
    std::memcpy(out.data() + at, &region, 2);
    at += 2;
  }
  return out;
}

}  // namespace spax
