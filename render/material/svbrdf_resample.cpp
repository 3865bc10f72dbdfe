#include "render/material/svbrdf_resample.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/material/svbrdf_ward.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

// Old texels k (centres at k, cells [k − ½, k + ½]) under the footprint [c − r, c + r], with the
// length of their overlap as weight; r = 0: the texel under c.
std::vector<std::pair<std::size_t, double>> box_weights(double c, double r, std::size_t n) {
  std::vector<std::pair<std::size_t, double>> w;
  const long first = std::max(0L, static_cast<long>(std::floor(c - r + 0.5))), last = std::min(static_cast<long>(n) - 1, static_cast<long>(std::ceil(c + r - 0.5)));
  for (long k = first; k <= last; ++k) {
    const double overlap = std::min(c + r, k + 0.5) - std::max(c - r, k - 0.5);
    if (overlap > 0) w.emplace_back(static_cast<std::size_t>(k), overlap);
  }
  if (w.empty()) w.emplace_back(static_cast<std::size_t>(std::clamp(std::lround(c), 0L, static_cast<long>(n) - 1)), 1.0);
  return w;
}

}  // namespace

Material resample_svbrdf(const Material& material, const TexelRaster& raster) {
  const auto* src = dynamic_cast<const SvbrdfWard*>(&material.primary());
  if (!src) throw InputError("resampling: '" + material.name + "' is not a Lambert + Ward SVBRDF");
  const Heightfield& hf = material.heightfield;
  const std::size_t W = raster.width, H = raster.height, bands = src->grid().count, sw = src->width();
  auto out = std::make_shared<SvbrdfWard>(W, H, src->grid(), src->variant(), src->fresnel());
  std::vector<float> heights(W * H);
  std::vector<std::uint16_t> regions(material.regions.empty() ? 0 : W * H);
  const bool point = raster.filter == TexelRaster::Filter::Point;
  const double r = point ? 0.0 : 0.5 * raster.pitch_mm / hf.pitch();  // 0: the texel under the centre
  parallel_for(H, [&](std::size_t row_begin, std::size_t row_end) {
    std::vector<double> kd(bands), ks(bands);
    for (std::size_t j = row_begin; j < row_end; ++j) {
      const double v = (raster.origin_y_mm + static_cast<double>(j) * raster.pitch_mm + 0.5 * hf.extent_y()) / hf.pitch();
      const auto wy = box_weights(v, r, hf.height());
      for (std::size_t i = 0; i < W; ++i) {
        const double u = (raster.origin_x_mm + static_cast<double>(i) * raster.pitch_mm + 0.5 * hf.extent_x()) / hf.pitch();
        const auto wx = box_weights(u, r, hf.width());
        std::fill(kd.begin(), kd.end(), 0.0), std::fill(ks.begin(), ks.end(), 0.0);
        double total = 0, height = 0, f0 = 0, ln_ax = 0, ln_ay = 0, c2 = 0, s2 = 0;
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        std::map<std::uint16_t, double> region_weight;
        for (const auto& [y, a] : wy)
          for (const auto& [x, b] : wx) {
            const double w = a * b;
            const std::size_t t = y * sw + x;
            total += w, height += w * hf.at(x, y), f0 += w * src->f0[t];
            ln_ax += w * std::log(src->alpha_x[t]), ln_ay += w * std::log(src->alpha_y[t]);
            c2 += w * std::cos(2.0 * src->phi[t]), s2 += w * std::sin(2.0 * src->phi[t]);
            normal += w * src->normal[t].cast<double>();
            for (std::size_t k = 0; k < bands; ++k) kd[k] += w * src->kd[t * bands + k], ks[k] += w * src->ks[t * bands + k];
            if (!regions.empty()) region_weight[material.regions[t]] += w;
          }
        const std::size_t t = j * W + i;
        heights[t] = static_cast<float>(point ? hf.height_at(u, v) : height / total);
        out->f0[t] = static_cast<float>(f0 / total);
        out->alpha_x[t] = static_cast<float>(std::exp(ln_ax / total)), out->alpha_y[t] = static_cast<float>(std::exp(ln_ay / total));
        out->phi[t] = static_cast<float>(0.5 * std::atan2(s2, c2));
        out->normal[t] = normal.normalized().cast<float>();
        for (std::size_t k = 0; k < bands; ++k) out->kd[t * bands + k] = static_cast<float>(kd[k] / total), out->ks[t * bands + k] = static_cast<float>(ks[k] / total);
        if (!regions.empty())
          regions[t] = std::max_element(region_weight.begin(), region_weight.end(), [](const auto& p, const auto& q) { return p.second < q.second; })->first;
      }
    }
  });
  Material m;
  m.name = material.name + " at " + format_number(raster.pitch_mm) + " mm";
  m.heightfield = Heightfield(W, H, raster.pitch_mm, std::move(heights));
  m.representations.push_back(out);
  m.regions = std::move(regions);
  m.region_names = material.region_names;
  m.metadata = material.metadata;
  return m;
}

}  // namespace spax
