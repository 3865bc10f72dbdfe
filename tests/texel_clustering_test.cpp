#include <catch2/catch.hpp>

#include <random>

#include "fit/svbrdf/texel_clustering.hpp"
#include "spectral/error.hpp"

using namespace spax;

TEST_CASE("texel clustering: separated blobs are found whole, deterministically, in the input's units") {
  // Three blobs in (albedo, specular ratio), on very different scales.
  const double centre[3][2] = {{0.1, 50}, {0.5, 5}, {0.8, 200}};
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0, 1);
  std::vector<float> features;
  std::vector<int> truth;
  for (int i = 0; i < 3000; ++i) {
    const int c = i % 3;
    features.push_back(static_cast<float>(centre[c][0] + 0.01 * noise(rng)));
    features.push_back(static_cast<float>(centre[c][1] + 1.0 * noise(rng)));
    truth.push_back(c);
  }
  std::vector<std::uint8_t> valid(3000, 1);
  valid[7] = 0;
  const TexelClusters a = cluster_texels(features, 2, valid, 3), b = cluster_texels(features, 2, valid, 3);
  CHECK(a.label == b.label);
  CHECK(a.label[7] == -1);
  // Each true blob maps to one cluster, and that cluster's centre is the blob's.
  for (int c = 0; c < 3; ++c) {
    const std::int32_t label = a.label[static_cast<std::size_t>(c)];  // texel c is the first of blob c
    std::size_t same = 0, total = 0;
    for (std::size_t i = 0; i < truth.size(); ++i)
      if (truth[i] == c && valid[i]) total++, same += a.label[i] == label;
    CHECK(same == total);
    CHECK(a.centres(label, 0) == Approx(centre[c][0]).margin(0.002));
    CHECK(a.centres(label, 1) == Approx(centre[c][1]).margin(0.2));
  }
  CHECK_THROWS_AS(cluster_texels(features, 2, std::vector<std::uint8_t>(3000, 0), 3), InputError);
  CHECK_THROWS_AS(cluster_texels(features, 3, valid, 3), InputError);
}
