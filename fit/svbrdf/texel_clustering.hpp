// Clustering of texels by appearance (k-means on per-band albedo and a specular indicator), so a
// fit per cluster can seed each texel's fit and fill the texels whose own fit fails.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace spax {

struct TexelClusters {
  std::vector<std::int32_t> label;  // per texel, −1 for texels left out
  Eigen::MatrixXd centres;          // k × dims, in the input's units
  std::vector<std::size_t> sizes;
};

// Lloyd's k-means on the valid texels' feature rows (texel-major, `dims` per texel), each
// dimension scaled by its robust spread first; k-means++ seeding from a fixed seed, so the
// result is the same on every run. InputError for k < 1 or fewer valid texels than k.
TexelClusters cluster_texels(const std::vector<float>& features, std::size_t dims, const std::vector<std::uint8_t>& valid, std::size_t k,
                             std::uint64_t seed = 1, int iterations = 50);

}  // namespace spax
