// `spax color lab | delta-e | illuminant`: the colorimetry core on the command line.
#include <cstdio>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/spectrum_source.hpp"
#include "formats/base/json.hpp"
#include "formats/base/numeric_csv.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/cct.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/reflectance_integration.hpp"

namespace spax::cli {
namespace {

const char* kLabHelp =
    "usage: spax color lab --in SPECTRA [--illuminant NAME|FILE] [--observer 1931|1964]\n"
    "                      [--method auto|cie015|astm-e308|astm-e308-bandpass] [--grid 380:780:5] [--json]\n\n"
    "XYZ (perfect white Y = 100) and L*a*b* (reference white: the illuminant's) of each reflectance\n"
    "spectrum in SPECTRA (.csv: wavelength column then one column per spectrum; or CGATS .sp/.ti3/.cie).\n"
    "Spectra measured at 10 or 20 nm (a regular interval above 5 nm on the grid through 360 nm) are\n"
    "summed at their own wavelengths with ASTM E308's weighting factors, derived as ASTM E2022 does from\n"
    "the 1 nm CMFs and illuminant (astm-e308; astm-e308-bandpass also corrects for a triangular bandpass\n"
    "equal to the interval, for data not corrected by the instrument); other spectra are interpolated\n"
    "to the grid and summed there (cie015: CIE 015, default grid 380:780:5). Either way a reflectance is\n"
    "extended by its end values and an illuminant is zero outside its table. --method auto (default)\n"
    "chooses; the output names the method. Defaults: D65, 1931.\n";

const char* kDeltaEHelp =
    "usage: spax color delta-e --in PAIRS.csv [--formula 76|94|94t|cmc|cmc11|2000] [--json]\n\n"
    "Colour difference of each row of PAIRS.csv (columns L1,a1,b1,L2,a2,b2), in input order.\n"
    "94 = CIE94 graphic arts, 94t = textiles, cmc = CMC 2:1, cmc11 = CMC 1:1; for the asymmetric\n"
    "formulas (94, cmc) the first colour is the reference. Default 2000.\n";

const char* kIlluminantHelp =
    "usage: spax color illuminant NAME|FILE [--grid 380:780:5] [--observer 1931|1964] [-o OUT.csv|OUT.sp] [--json]\n\n"
    "The SPD on the grid (CSV on stdout, or written to OUT), with its chromaticity x, y, CCT and Duv.\n"
    "Names: A, E, D50, D55, D65, D75, D<T>K (daylight, 4000..25000 K), BB<T>K (blackbody),\n"
    "FL1..FL12 (F1..F12), FL3.1..FL3.15, HP1..HP5, LED-B1..B5, LED-BH1, LED-RGB1, LED-V1, LED-V2, ID50, ID65.\n";


int color_lab(const std::vector<std::string>& argv) {
  const Args args(argv, 3, {{"--in", true}, {"--illuminant", true}, {"--observer", true}, {"--method", true}, {"--grid", true}, {"--json", false}},
                  "spax color lab");
  if (args.help()) return std::cout << kLabHelp, 0;
  const SampledSpectrum illuminant = illuminant_from_argument(args.get_or("--illuminant", "D65"));
  const Observer& observer = Observer::by_name(args.get_or("--observer", "1931"));
  std::optional<WavelengthGrid> grid;
  if (auto g = args.get("--grid")) grid = WavelengthGrid::parse(*g);
  const std::string path = args.required("--in");
  const SpectralTable spectra = read_spectra(path);
  ReflectanceIntegration integration;
  try {
    integration = reflectance_integration(observer, illuminant, spectra.wavelengths, args.get_or("--method", "auto"), grid);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }

  Json json;
  json.begin_object().key("illuminant").value(illuminant.name).key("observer").value(observer.name).key("method").value(integration.method);
  if (grid || integration.method.starts_with("cie015")) json.key("grid").value((grid ? *grid : kDefaultIntegrationGrid).to_string());
  json.key("white").numbers(integration.white.data(), 3).key("samples").begin_array();
  std::string text = "# illuminant " + illuminant.name + ", observer " + observer.name + ", method " + integration.method + "\n";
  text += "name,X,Y,Z,L,a,b\n";
  for (std::size_t i = 0; i < spectra.size(); ++i) {
    const Eigen::Vector3d xyz = integration.xyz(spectra.columns[i]);
    const Eigen::Vector3d lab = xyz_to_lab(xyz, integration.white);
    json.begin_object().key("name").value(spectra.names[i]).key("XYZ").numbers(xyz.data(), 3);
    json.key("Lab").numbers(lab.data(), 3).end_object();
    text += spectra.names[i];
    for (double v : {xyz.x(), xyz.y(), xyz.z(), lab.x(), lab.y(), lab.z()}) text.append(",").append(format_fixed(v, 4));
    text += "\n";
  }
  json.end_array().end_object();
  std::cout << (args.flag("--json") ? json.str() + "\n" : text);
  return 0;
}

int color_delta_e(const std::vector<std::string>& argv) {
  const Args args(argv, 3, {{"--in", true}, {"--formula", true}, {"--json", false}}, "spax color delta-e");
  if (args.help()) return std::cout << kDeltaEHelp, 0;
  const std::string formula = args.get_or("--formula", "2000");
  validate_delta_e_formula(formula);
  const std::string path = args.required("--in");
  const NumericTable table = parse_numeric_csv(detail::read_text_file(path), path, 6);
  std::size_t c[6];
  const char* names[6] = {"L1", "a1", "b1", "L2", "a2", "b2"};
  for (int i = 0; i < 6; ++i) c[i] = table.column(names[i], path);
  std::vector<double> result;
  for (const auto& row : table.rows)
    result.push_back(delta_e_by_formula(formula, {row[c[0]], row[c[1]], row[c[2]]}, {row[c[3]], row[c[4]], row[c[5]]}));
  if (args.flag("--json")) {
    Json json;
    json.begin_object().key("formula").value(formula).key("deltaE").numbers(result.data(), result.size()).end_object();
    std::cout << json.str() << "\n";
  } else {
    std::cout << "deltaE" << formula << "\n";
    for (double d : result) std::cout << format_fixed(d, 4) << "\n";
  }
  return 0;
}

int color_illuminant(const std::vector<std::string>& argv) {
  const Args args(argv, 3, {{"--grid", true}, {"--observer", true}, output_option("-o", OutputKind::File), {"--json", false}}, "spax color illuminant");
  if (args.help()) return std::cout << kIlluminantHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax color illuminant: give one illuminant NAME or FILE (see --help)");
  const SampledSpectrum spd = illuminant_from_argument(args.positional()[0]);
  const Observer& observer = Observer::by_name(args.get_or("--observer", "1931"));
  const WavelengthGrid grid = args.get("--grid") ? WavelengthGrid::parse(*args.get("--grid")) : kDefaultIntegrationGrid;
  const Spectrum on_grid = spd.resampled(grid, Extrapolation::Zero);
  const Eigen::Vector3d xyY = xyz_to_xyY(emission_xyz(observer, spd, grid));
  // CCT is defined on the 1931 observer's (u, v) whatever observer the chromaticity uses.
  const Eigen::Vector3d xy1931 = xyz_to_xyY(emission_xyz(Observer::cie1931(), spd, grid));
  const ColorTemperature t = correlated_color_temperature({xy1931.x(), xy1931.y()});

  SpectralTable table{{}, {spd.name}, {std::vector<double>(on_grid.values().begin(), on_grid.values().end())}};
  for (std::size_t k = 0; k < grid.count; ++k) table.wavelengths.push_back(grid[k]);
  if (auto out = args.get("-o")) write_spectra(*out, table, SpectraKind::Emission);

  if (args.flag("--json")) {
    Json json;
    json.begin_object().key("name").value(spd.name).key("observer").value(observer.name).key("grid").value(grid.to_string());
    json.key("x").value(xyY.x()).key("y").value(xyY.y()).key("CCT").value(t.cct).key("Duv").value(t.duv);
    json.key("wavelengths").numbers(table.wavelengths.data(), grid.count);
    json.key("values").numbers(table.columns[0].data(), grid.count).end_object();
    std::cout << json.str() << "\n";
  } else {
    std::cout << "# " << spd.name << ": x " << format_fixed(xyY.x(), 5) << ", y " << format_fixed(xyY.y(), 5) << " (observer "
              << observer.name << ", grid " << grid.to_string() << "), CCT " << format_fixed(t.cct, 0) << " K, Duv "
              << format_fixed(t.duv, 5) << "\n";
    if (!args.get("-o")) {
      std::cout << "wavelength_nm," << spd.name << "\n";
      for (std::size_t k = 0; k < grid.count; ++k) std::cout << grid[k] << "," << table.columns[0][k] << "\n";
    }
  }
  return 0;
}

const char* kColorHelp =
    "usage: spax color lab|delta-e|illuminant|calibrate [options]   (spax color SUBCOMMAND --help)\n";

}  // namespace

int run_color(const std::vector<std::string>& argv) {
  if (argv.size() < 3 || argv[2] == "--help" || argv[2] == "-h") return std::cout << kColorHelp, argv.size() < 3 ? 2 : 0;
  if (argv[2] == "lab") return color_lab(argv);
  if (argv[2] == "delta-e") return color_delta_e(argv);
  if (argv[2] == "illuminant") return color_illuminant(argv);
  if (argv[2] == "calibrate") return run_color_calibrate(argv);
  throw InputError("spax color: unknown subcommand '" + argv[2] + "' (lab, delta-e, illuminant, calibrate)");
}

}  // namespace spax::cli
