// MERL's isotropic BRDF tables (Matusik et al. 2003, ".binary"): three int32 dimensions
// (90, 90, 180), then 3 × 90 × 90 × 180 doubles, the R, G and B planes, indexed by
// (θh, θd, φd) in Rusinkiewicz's half/difference angles with θh through a square root, and
// scaled by 1/1500, 1.15/1500, 1.66/1500 (MERL's BRDFRead.cpp). Negative: no data.
#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "formats/measured/brdf_measurement.hpp"

namespace spax {

inline constexpr int kMerlThetaH = 90, kMerlThetaD = 90, kMerlPhiD = 180;
inline constexpr std::size_t kMerlCells = std::size_t(kMerlThetaH) * kMerlThetaD * kMerlPhiD;
inline constexpr std::array<double, 3> kMerlScale = {1.0 / 1500, 1.15 / 1500, 1.66 / 1500};

struct MerlTable {
  std::vector<double> values;  // the file's doubles: 3 planes of kMerlCells, unscaled
};

// Whether a file starts with MERL's dimensions (the format has no magic number; read_merl checks the size).
bool looks_like_merl(const std::filesystem::path& path);
// InputError naming the file, the offset and the problem for a wrong size or dimensions.
MerlTable read_merl(const std::filesystem::path& path);
void write_merl(const std::filesystem::path& path, const MerlTable& table);

// The cell of a pair of directions (z = normal), as BRDFRead.cpp's lookup_brdf_val finds it.
std::size_t merl_cell(const Eigen::Vector3d& wi, const Eigen::Vector3d& wo);
// RGB BRDF (1/sr) at a pair of directions: the cell's values, scaled; negative where no data.
Eigen::Vector3d merl_lookup(const MerlTable& table, const Eigen::Vector3d& wi, const Eigen::Vector3d& wo);
// A pair of directions inside cell (θh index, θd index, φd index), at its lower corner nudged
// inward, so that merl_cell of it is that cell.
void merl_cell_directions(int theta_h, int theta_d, int phi_d, Eigen::Vector3d& wi, Eigen::Vector3d& wo);
// A table of f (RGB, 1/sr) at every cell's directions: how a model becomes a MERL file.
MerlTable merl_table(const std::function<Eigen::Vector3d(const Eigen::Vector3d& wi, const Eigen::Vector3d& wo)>& f);

// The table's cells as points (cells with data, both directions above the horizon), every
// θh, every `stride`-th θd and 2·stride-th φd: a fit does not need all 1.46 million.
BrdfMeasurement merl_measurement(const MerlTable& table, const std::string& source, int stride = 3);

}  // namespace spax
