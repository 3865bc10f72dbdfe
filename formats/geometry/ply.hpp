// Point clouds as PLY (binary little-endian: float x, y, z in mm, and a float quality), the format
// MeshLab, CloudCompare and Open3D read.
#pragma once
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace spax {

struct PlyPoint {
  Eigen::Vector3f position;
  float quality;  // e.g. the triangulation's ray gap in mm
};

// The PLY bytes (for writing atomically with the rest of an output).
std::string ply_bytes(const std::vector<PlyPoint>& points, const std::string& comment);
// Reads what ply_bytes wrote (binary little-endian x, y, z, quality); InputError otherwise.
std::vector<PlyPoint> read_ply(const std::filesystem::path& path);

}  // namespace spax
