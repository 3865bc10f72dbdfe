// `spax color calibrate`: a linear band → XYZ correction from a chart with a CGATS reference,
// with ΔE00 per patch (fitted, and with the patch held out of the fit).
#include <cstdio>
#include <iostream>
#include <map>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/spectrum_source.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/spectra/colour_matrix.hpp"
#include "formats/spectra/cgats.hpp"
#include "formats/base/json.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/camera/colour_correction.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kCalibrateHelp =
    "usage: spax color calibrate --measured BANDS.csv --reference CHART.cie [--illuminant D50] [-o MATRIX.csv]\n"
    "                            [--report REPORT.json]\n\n"
    "Fits the 3 × N matrix that takes a camera's N band values (or RGB) of each chart patch to the\n"
    "chart's reference XYZ (least squares, weighted by 1 / (Y + 1)), and prints ΔE00 per patch, fitted\n"
    "and with that patch held out of the fit. BANDS.csv: a band column (centre nm, or 1, 2, 3 for RGB)\n"
    "then one column per patch named as in the reference. CHART.cie: CGATS with XYZ_X/Y/Z or\n"
    "LAB_L/A/B (e.g. ArgyllCMS's ref/ColorChecker.cie); L*a*b* is taken back to XYZ with the white of\n"
    "--illuminant (default D50, the reference's). MATRIX.csv: a comment naming the white it was fitted\n"
    "under (# white_xyz X Y Z (NAME)), then one row per band, columns X, Y, Z (spax hdr merge\n"
    "--colour-matrix reads it).\n";

}  // namespace

int run_color_calibrate(const std::vector<std::string>& argv) {
  const Args args(argv, 3, {{"--measured", true}, {"--reference", true}, {"--illuminant", true}, output_option("-o", OutputKind::File), output_option("--report", OutputKind::File)},
                  "spax color calibrate");
  if (args.help()) return std::cout << kCalibrateHelp, 0;
  const std::string measured_path = args.required("--measured"), reference_path = args.required("--reference");
  const SampledSpectrum illuminant = illuminant_from_argument(args.get_or("--illuminant", "D50"));
  const TristimulusWeights weights = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant);
  const SpectralTable measured = read_spectra(measured_path);
  const ChartReference chart =
      chart_reference_from_cgats(parse_cgats(detail::read_text_file(reference_path), reference_path), reference_path, weights.white);
  std::map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < chart.names.size(); ++i) by_name.emplace(chart.names[i], i);

  const Eigen::Index patches = static_cast<Eigen::Index>(measured.size()), bands = static_cast<Eigen::Index>(measured.wavelengths.size());
  Eigen::MatrixXd values(patches, bands), reference(patches, 3);
  for (Eigen::Index p = 0; p < patches; ++p) {
    const std::string& name = measured.names[static_cast<std::size_t>(p)];
    auto it = by_name.find(name);
    if (it == by_name.end()) throw InputError(measured_path + ": patch '" + name + "' is not in " + reference_path);
    for (Eigen::Index b = 0; b < bands; ++b) values(p, b) = measured.columns[static_cast<std::size_t>(p)][static_cast<std::size_t>(b)];
    reference.row(p) = chart.xyz[it->second].transpose();
  }
  const ColourCorrection fit = fit_colour_correction(values, reference, weights.white);

  std::printf("%-12s %8s %10s\n", "patch", "ΔE00", "held out");
  for (Eigen::Index p = 0; p < patches; ++p)
    std::printf("%-12s %8s %10s\n", measured.names[static_cast<std::size_t>(p)].c_str(), format_fixed(fit.delta_e[static_cast<std::size_t>(p)]).c_str(),
                format_fixed(fit.delta_e_held_out[static_cast<std::size_t>(p)]).c_str());
  std::printf("mean ΔE00 %s (max %s), held out %s; %zu of the reference's %zu patches measured, %ld bands\n", format_fixed(fit.mean()).c_str(),
              format_fixed(fit.max()).c_str(), format_fixed(fit.mean_held_out()).c_str(), measured.size(), chart.names.size(), static_cast<long>(bands));

  if (auto out = args.get("-o")) write_colour_matrix(*out, {measured.wavelengths, fit.matrix, weights.white, illuminant.name});
  if (auto report = args.get("--report")) {
    Json j;
    j.begin_object().key("illuminant").value(illuminant.name).key("white").numbers(weights.white.data(), 3);
    j.key("mean_delta_e00").value(fit.mean()).key("max_delta_e00").value(fit.max()).key("mean_delta_e00_held_out").value(fit.mean_held_out());
    j.key("patches").begin_array();
    for (Eigen::Index p = 0; p < patches; ++p) {
      const Eigen::Vector3d predicted = fit.matrix * values.row(p).transpose();
      const Eigen::Vector3d lab_ref = xyz_to_lab(reference.row(p).transpose(), weights.white), lab = xyz_to_lab(predicted, weights.white);
      j.begin_object().key("name").value(measured.names[static_cast<std::size_t>(p)]).key("reference_lab").numbers(lab_ref.data(), 3)
          .key("calibrated_lab").numbers(lab.data(), 3).key("delta_e00").value(fit.delta_e[static_cast<std::size_t>(p)])
          .key("delta_e00_held_out").value(fit.delta_e_held_out[static_cast<std::size_t>(p)]).end_object();
    }
    j.end_array().end_object();
    write_file_atomically(*report, j.str() + "\n");
  }
  return 0;
}

}  // namespace spax::cli
