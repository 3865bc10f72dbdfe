#include "formats/viewer/viewer_btf.hpp"

#include <algorithm>

#include "formats/viewer/viewer_data.hpp"

namespace spax {
namespace {

// The rings by rising inclination, (θ, first entry, count, 0), and their directions by azimuth,
// (φ, direction index, the light's scale, 0): DirectionInterpolation's own tables.
std::size_t write_rings(Json& j, const DirectionInterpolation& sampling, const std::vector<float>& scales) {
  std::vector<float> rings, directions;
  for (const auto& ring : sampling.rings()) {
    rings.insert(rings.end(), {static_cast<float>(ring.theta), static_cast<float>(directions.size() / 4), static_cast<float>(ring.by_phi.size()), 0.0f});
    for (const auto& [phi, index] : ring.by_phi)
      directions.insert(directions.end(), {static_cast<float>(phi), static_cast<float>(index), scales.empty() ? 1.0f : scales[index], 0.0f});
  }
  const std::size_t bytes = vec4_table_bytes(rings.size() / 4) + vec4_table_bytes(directions.size() / 4);
  j.begin_object().key("rings");
  write_vec4_table(j, std::move(rings));
  j.key("directions");
  write_vec4_table(j, std::move(directions));
  j.end_object();
  return bytes;
}

}  // namespace

BtfViewerTables write_btf_viewer_tables(Json& j, const BtfDfmfRepresentation& rep, std::size_t max_components) {
  const DfmfBtf& btf = rep.btf();
  const std::size_t channels = btf.channels.size(), texels = btf.texels(), rows = btf.rows();
  BtfViewerTables out;
  for (const DfmfChannel& c : btf.channels) out.stored_components = std::max(out.stored_components, static_cast<std::size_t>(c.S.size()));
  out.components = std::min(out.stored_components, max_components);
  out.truncation_error = truncated_decode_error(btf, out.components);
  const std::size_t quads = (out.components + 3) / 4;  // vec4 per channel and row (or texel)

  // Entry (i · channels + c) · quads + q holds components 4q … 4q + 3 of channel c's row i.
  auto factor_table = [&](std::size_t count, auto matrix_of) {
    std::vector<float> v(count * channels * quads * 4, 0.0f);
    for (std::size_t c = 0; c < channels; ++c) {
      const Eigen::MatrixXf& m = matrix_of(btf.channels[c]);
      const auto k = std::min<Eigen::Index>(m.cols(), static_cast<Eigen::Index>(out.components));
      for (std::size_t i = 0; i < count; ++i)
        for (Eigen::Index q = 0; q < k; ++q) v[((i * channels + c) * quads) * 4 + static_cast<std::size_t>(q)] = m(static_cast<Eigen::Index>(i), q);
    }
    return v;
  };
  j.begin_object().key("channels").value(static_cast<double>(channels)).key("components").value(static_cast<double>(out.components));
  j.key("stored_components").value(static_cast<double>(out.stored_components)).key("truncation_error").value(out.truncation_error);
  j.key("colour_model").value(btf.colour_model).key("light_count").value(static_cast<double>(btf.lights.size()));
  j.key("u");
  write_vec4_table(j, factor_table(rows, [](const DfmfChannel& c) -> const Eigen::MatrixXf& { return c.U; }));
  j.key("sxv");
  write_vec4_table(j, factor_table(texels, [](const DfmfChannel& c) -> const Eigen::MatrixXf& { return c.SxV; }));
  j.key("views");
  out.shared_bytes = vec4_table_bytes(rows * channels * quads) + write_rings(j, rep.view_sampling(), {});
  j.key("lights");
  out.shared_bytes += write_rings(j, rep.light_sampling(), rep.light_scales());
  out.bytes_per_texel = channels * quads * 4 * sizeof(float) + 4 * sizeof(float);
  j.key("bytes_per_texel").value(static_cast<double>(out.bytes_per_texel)).key("shared_bytes").value(static_cast<double>(out.shared_bytes));
  j.end_object();
  return out;
}

}  // namespace spax
