#include "cli/demo/demo_btf.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/demo/demo_appearance.hpp"
#include "cli/demo_page.hpp"
#include "cli/number_arguments.hpp"
#include "cli/scan/scan_report.hpp"
#include "fit/btf/randomized_svd.hpp"
#include "fit/scan/svbrdf_comparison.hpp"
#include "fit/svbrdf/svbrdf_material.hpp"
#include "spectral/parallel.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/base/json.hpp"
#include "formats/material/spax_material.hpp"

namespace spax::cli {
namespace {

struct Variant {
  std::string name;
  double drop = 0;
  bool fill = true;
  SvbrdfComparison comparison;
  double seconds = 0;
};

// Error against component count on a crop small enough for the exact SVD: the luminance
// channel (ln Σ bands) of the resampled, hole-filled BTF, randomized (as the scan runs it) and exact.
struct ComponentTable {
  std::size_t texels = 0, rows = 0;
  std::vector<double> randomized, exact;
  double randomized_s = 0, exact_s = 0;
};

ComponentTable component_table(const SampleStore& store, const Heightfield& surface, const BtfScanOptions& o, std::size_t max_k) {
  // The central 32 × 32 texels (or the raster, if smaller).
  const std::size_t side = std::min<std::size_t>({32, store.width, store.height});
  const std::size_t x0 = (store.width - side) / 2, y0 = (store.height - side) / 2;
  const std::vector<BtfDirection> directions = ring_directions(o.sampling);
  const BtfResampler resampler(store, surface, 0, directions, directions, o.resample);
  const std::size_t rows = resampler.rows(), nb = store.bands.size();
  std::vector<std::size_t> texels;
  for (std::size_t y = y0; y < y0 + side; ++y)
    for (std::size_t x = x0; x < x0 + side; ++x) texels.push_back(y * store.width + x);
  ResampledBlock all;
  all.texels = texels.size(), all.rows = rows, all.bands = nb;
  all.values.resize(texels.size() * rows * nb), all.confidence.resize(texels.size() * rows);
  parallel_for_dynamic(texels.size(), 4, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) resampler.resample_texel(texels[i], &all.values[i * rows * nb], &all.confidence[i * rows]);
  });
  if (o.hole_fill) BtfHoleFiller(all, white_band(store.bands), o.fill).fill(all);
  Eigen::MatrixXf luminance(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(texels.size()));
  std::vector<float> channels(nb);
  for (std::size_t t = 0; t < texels.size(); ++t)
    for (std::size_t r = 0; r < rows; ++r) {
      decorrelate(spectral_colour_model(nb), &all.values[(t * rows + r) * nb], nb, channels.data());
      luminance(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = channels[0];
    }
  all = {};
  ComponentTable table;
  table.texels = texels.size(), table.rows = rows;
  ColumnBlocks a;
  a.rows = rows, a.cols = texels.size(), a.block = 128;
  a.read = [&](std::size_t first, std::size_t count, std::vector<Eigen::MatrixXf>& out) {
    out[0] = luminance.middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count));
  };
  auto t = std::chrono::steady_clock::now();
  table.randomized = randomized_svd(a, max_k, o.dfmf.svd).front().error_by_rank;
  table.randomized_s = seconds_since(t);
  t = std::chrono::steady_clock::now();
  table.exact = exact_svd(luminance, max_k).error_by_rank;
  table.exact_s = seconds_since(t);
  return table;
}

// A log-scale line chart of error against components, as inline SVG.
std::string error_plot(const ComponentTable& t) {
  const double w = 520, h = 300, left = 60, bottom = 40, top = 15, right = 15;
  const double lo = std::log10(std::max(1e-4, *std::min_element(t.exact.begin(), t.exact.end()) * 0.8)), hi = std::log10(std::max(t.exact.front(), t.randomized.front()) * 1.2);
  auto px = [&](std::size_t k) { return left + (w - left - right) * std::log2(static_cast<double>(k)) / std::log2(static_cast<double>(t.exact.size())); };
  auto py = [&](double e) { return top + (h - top - bottom) * (hi - std::log10(std::max(e, 1e-12))) / (hi - lo); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << w - left - right << "\" height=\"" << h - top - bottom << "\" fill=\"none\" stroke=\"#999\"/>\n";
  for (std::size_t k = 1; k <= t.exact.size(); k *= 2)
    s << "<text x=\"" << px(k) << "\" y=\"" << h - bottom + 15 << "\" text-anchor=\"middle\">" << k << "</text>\n";
  for (int e = static_cast<int>(std::ceil(lo)); e <= static_cast<int>(std::floor(hi)); ++e)
    s << "<text x=\"" << left - 5 << "\" y=\"" << py(std::pow(10.0, e)) + 4 << "\" text-anchor=\"end\">1e" << e << "</text>\n";
  s << "<text x=\"" << (left + w - right) / 2 << "\" y=\"" << h - 5 << "\" text-anchor=\"middle\">components</text>\n";
  s << "<text x=\"12\" y=\"" << (top + h - bottom) / 2 << "\" transform=\"rotate(-90 12 " << (top + h - bottom) / 2 << ")\" text-anchor=\"middle\">relative error</text>\n";
  for (const auto& [series, colour] : {std::pair{&t.exact, "#333"}, std::pair{&t.randomized, "#c40"}}) {
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
    for (std::size_t k = 1; k <= series->size(); ++k) s << px(k) << "," << py((*series)[k - 1]) << " ";
    s << "\"/>\n";
  }
  s << "<text x=\"" << w - right - 150 << "\" y=\"" << top + 18 << "\" fill=\"#333\">exact SVD</text><text x=\"" << w - right - 150 << "\" y=\"" << top + 34
    << "\" fill=\"#c40\">randomized (streamed)</text>\n</svg>\n";
  return s.str();
}

}  // namespace

void run_btf_demo(const DemoCapture& demo, ScanOptions options) {
  const std::filesystem::path& work = demo.work;
  options.btf = true, options.keep_store = true;
  options.hold_out = [&](const CalibratedFrame& f) { return demo.held_out.count(f.light) > 0; };
  auto t = std::chrono::steady_clock::now();
  const ScanResult scan = scan_folder(work / "capture", options, demo.quiet);
  write_spax(work / "material.spax", scan.material);
  const double scan_s = seconds_since(t);
  const Material truth = read_spax(work / "capture" / "truth.spax");
  const HeightRaster& raster = scan.geometry.raster;
  const Heightfield surface(raster.width, raster.height, raster.pitch_mm, raster.height_mm);
  const Eigen::MatrixXd sensitivities = band_sensitivities(demo.capture, scan.bands, options.grid);

  // Held-out error: the scan as made, without hole filling, and both with 30 % of each texel's samples removed.
  std::vector<Variant> variants = {{"all samples, hole filling", 0, true, {}, 0},
                                   {"all samples, no hole filling", 0, false, {}, 0},
                                   {"30 % of samples removed, hole filling", 0.3, true, {}, 0},
                                   {"30 % of samples removed, no hole filling", 0.3, false, {}, 0}};
  for (Variant& v : variants) {
    t = std::chrono::steady_clock::now();
    ScanResult variant = scan;
    if (v.drop > 0 || !v.fill) {
      BtfScanOptions o = options.btf_options;
      o.hole_fill = v.fill;
      const SampleStore thinned = v.drop > 0 ? thin_samples(*scan.store, v.drop) : SampleStore{};
      const BtfScanResult r = scan_btf(v.drop > 0 ? thinned : *scan.store, surface, o);
      variant.material = btf_material(r.compression.btf, raster, sensitivities, options.grid);
    }
    v.comparison = compare_svbrdf(variant, truth, demo.capture);
    v.seconds = v.drop == 0 && v.fill ? scan.seconds.at("btf") : seconds_since(t);
    if (!demo.quiet)
      std::printf("%-42s held-out relative RMSE %s over smooth texels, %s over all; %.0f s\n", v.name.c_str(),
                  format_fixed(v.comparison.smooth.rerender_rel_rmse, 4).c_str(), format_fixed(v.comparison.all.rerender_rel_rmse, 4).c_str(), v.seconds);
  }
  const SvbrdfRecovery& main = variants[0].comparison.smooth;

  t = std::chrono::steady_clock::now();
  const std::size_t max_k = 64;
  const ComponentTable table = component_table(*scan.store, surface, options.btf_options, max_k);
  const double table_s = seconds_since(t);
  double worst_ratio = 0;
  for (std::size_t k = 0; k < max_k; ++k) worst_ratio = std::max(worst_ratio, table.randomized[k] / std::max(table.exact[k], 1e-12));

  // Renders of the BTF against the truth, as the Ward demo judges its scan.
  const std::vector<AppearanceComparison> appearance = compare_appearance(work, scan.material, raster, truth);

  Json j;
  j.begin_object().key("size").value(demo.size).key("model").value("btf");
  j.key("held_out").begin_array();
  for (const Variant& v : variants) {
    j.begin_object().key("variant").value(v.name).key("removed_fraction").value(v.drop).key("hole_filling").value(v.fill);
    j.key("rerender_rel_rmse").value(v.comparison.smooth.rerender_rel_rmse).key("rerender_rel_median").value(v.comparison.smooth.rerender_rel_median);
    j.key("rerender_rel_rmse_all_texels").value(v.comparison.all.rerender_rel_rmse).key("sampling_floor_rel_rmse").value(v.comparison.smooth.sampling_floor_rel_rmse);
    j.key("measured_rel_rmse").value(v.comparison.smooth.measured_rel_rmse).key("seconds").value(v.seconds).key("regions").begin_object();
    for (const SvbrdfRecovery::Region& r : v.comparison.smooth.regions) j.key(r.name).value(r.rerender_rel_rmse);
    j.end_object().end_object();
  }
  j.end_array().key("regions").begin_array();
  for (const SvbrdfRecovery::Region& r : main.regions)
    j.begin_object().key("region").value(r.name).key("rerender_rel_rmse").value(r.rerender_rel_rmse).key("sampling_floor_rel_rmse").value(r.sampling_floor_rel_rmse).end_object();
  j.end_array().key("texels").value(static_cast<double>(main.texels)).key("held_out_samples").value(static_cast<double>(main.held_out_samples));
  j.key("components").begin_object().key("texels").value(static_cast<double>(table.texels)).key("direction_pairs").value(static_cast<double>(table.rows));
  j.key("randomized").begin_array();
  for (double e : table.randomized) j.value(e);
  j.end_array().key("exact").begin_array();
  for (double e : table.exact) j.value(e);
  j.end_array().key("worst_ratio").value(worst_ratio).key("randomized_s").value(table.randomized_s).key("exact_s").value(table.exact_s).end_object();
  j.key("timing_s").begin_object().key("simulate").value(demo.simulate_s).key("scan").value(scan_s).key("components").value(table_s).end_object();
  appearance_json(j, appearance);
  j.key("scan").raw(scan_report_json(scan).str());
  j.end_object();
  write_file_atomically(work / "report.json", j.str() + "\n");

  std::ostringstream html;
  html << demo_page_head("spax demo: BTF") << "<h1>spax demo: builtin:tile as a BTF</h1>\n";
  html << "<p>The virtual tac7 capture (" << demo.capture.frames.size() << " frames, " << demo.held_out.size() << " white LEDs held out), resampled onto "
       << scan.btf.compression.btf.views.size() << " × " << scan.btf.compression.btf.lights.size() << " view and light directions per texel ("
       << scan.btf.compression.btf.channels.size() << " spectral channels), holes filled, and compressed as DFMF with up to "
       << scan.btf.compression.btf.channels.front().S.size() << " components per channel.</p>\n";
  html << "<h2>Held-out samples against the truth</h2>\n<p>Relative RMSE ‖BTF − truth‖ / ‖truth‖ over the held-out samples of the " << main.texels
       << " smooth texels (" << main.held_out_samples << " samples). The sampling floor is the truth itself tabulated on the same directions and "
       << "interpolated as the BTF is: what the sampling can hold, with no measurement and no compression.</p>\n<table><tr><th>variant</th><th>relative RMSE</th>"
       << "<th>all texels</th><th>median relative error</th><th>time, s</th></tr>\n";
  for (const Variant& v : variants)
    html << "<tr><td>" << v.name << "</td><td>" << format_fixed(v.comparison.smooth.rerender_rel_rmse, 4) << "</td><td>" << format_fixed(v.comparison.all.rerender_rel_rmse, 4)
         << "</td><td>" << format_fixed(v.comparison.smooth.rerender_rel_median, 4) << "</td><td>" << format_fixed(v.seconds, 0) << "</td></tr>\n";
  html << "<tr><td>sampling floor (the truth on the same directions)</td><td>" << format_fixed(main.sampling_floor_rel_rmse, 4) << "</td><td>"
       << format_fixed(variants[0].comparison.all.sampling_floor_rel_rmse, 4) << "</td><td></td><td></td></tr>\n</table>\n";
  html << "<p>Per region of the tile (smooth texels): each variant, and the sampling floor.</p>\n<table><tr><th>region</th>";
  for (const Variant& v : variants) html << "<th>" << v.name << "</th>";
  html << "<th>sampling floor</th></tr>\n";
  for (std::size_t i = 0; i < main.regions.size(); ++i) {
    html << "<tr><td>" << main.regions[i].name << "</td>";
    for (const Variant& v : variants) html << "<td>" << (i < v.comparison.smooth.regions.size() ? format_fixed(v.comparison.smooth.regions[i].rerender_rel_rmse, 4) : "") << "</td>";
    html << "<td>" << format_fixed(main.regions[i].sampling_floor_rel_rmse, 4) << "</td></tr>\n";
  }
  html << "</table>\n";
  html << "<h2>Error against component count</h2>\n<p>The luminance channel (ln Σ bands) of the central " << table.texels << " texels, " << table.rows
       << " direction pairs: the streamed randomized SVD against the exact SVD (worst ratio " << format_fixed(worst_ratio, 4) << ").</p>\n" << error_plot(table);
  html << "<table><tr><th>components</th><th>randomized</th><th>exact</th><th>ratio</th></tr>\n";
  for (std::size_t k = 1; k <= max_k; k = k < 8 ? k + 1 : k * 2)
    html << "<tr><td>" << k << "</td><td>" << format_fixed(table.randomized[k - 1], 5) << "</td><td>" << format_fixed(table.exact[k - 1], 5) << "</td><td>"
         << format_fixed(table.randomized[k - 1] / std::max(table.exact[k - 1], 1e-12), 4) << "</td></tr>\n";
  html << "</table>\n";
  html << appearance_html(appearance, raster.pitch_mm, truth.heightfield.pitch());
  html << "</body></html>\n";
  write_file_atomically(work / "index.html", html.str());

  if (!demo.quiet) {
    std::printf("sampling floor (the truth on the same directions): %s over smooth texels\n", format_fixed(main.sampling_floor_rel_rmse, 4).c_str());
    std::printf("per region (smooth texels): the four variants above in order, then the sampling floor\n");
    for (std::size_t i = 0; i < main.regions.size(); ++i) {
      std::printf("  %-22s", main.regions[i].name.c_str());
      for (const Variant& v : variants) std::printf(" %8s", i < v.comparison.smooth.regions.size() ? format_fixed(v.comparison.smooth.regions[i].rerender_rel_rmse, 4).c_str() : "");
      std::printf(" %8s\n", format_fixed(main.regions[i].sampling_floor_rel_rmse, 4).c_str());
    }
    std::printf("error against components (luminance, %zu texels): randomized / exact worst ratio %s over 1..%zu\n", table.texels, format_fixed(worst_ratio, 4).c_str(), max_k);
    for (std::size_t k : {1, 2, 4, 8, 16, 32, 64})
      std::printf("  %2zu components: randomized %s, exact %s\n", k, format_fixed(table.randomized[k - 1], 5).c_str(), format_fixed(table.exact[k - 1], 5).c_str());
  }
}

}  // namespace spax::cli
