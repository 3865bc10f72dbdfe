// The spax executable: dispatches to a subcommand and turns errors into one message and an
// exit code (2 for bad input, 1 for anything unexpected).
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/ranks.hpp"
#include "spax/version.hpp"
#include "spectral/error.hpp"

namespace spax::cli {

std::string overview_help() {
  return "spax " SPAX_VERSION_STRING " — measured, multi-spectral material appearance\n\n"
         "usage: spax COMMAND [options]   (spax COMMAND --help for each)\n\n"
         "commands:\n"
         "  color lab         reflectance spectra → XYZ and L*a*b* under an illuminant\n"
         "  color delta-e     colour differences (CIE76, CIE94, CMC l:c, CIEDE2000) of L*a*b* pairs\n"
         "  color illuminant  an illuminant's SPD, chromaticity and CCT\n"
         "  color calibrate   a band/RGB → XYZ matrix from a chart with a CGATS reference, ΔE00 per patch\n"
         "  render            relight a material under an illuminant (spectral or RGB) to PNG or EXR\n"
         "  audit             spectral vs RGB relighting under several illuminants: ΔE00 maps, tables, report\n"
         "  material          write a built-in material as a .spax file\n"
         "  info              what a .spax file holds, and whether its checksums hold\n"
         "  convert           re-encode a .spax file, or turn it into / from a folder of EXR maps\n"
         "  patterns          the Gray-code structured-light patterns of a projector, as PNGs\n"
         "  simulate          the virtual scanner: a capture of a material by builtin:tac7\n"
         "  capture check     validate a capture folder and say what it holds\n"
         "  hdr               a capture folder to calibrated HDR frames (spax hdr CAPTURE -o DIR)\n"
         "  hdr merge         merge exposure brackets of a photograph into a linear HDR EXR\n"
         "  geometry          structured light → height raster in mm (+ confidence, normals, PLY points)\n"
         "  calibrate         a capture → its device's geometry from the holder's markers and the structured light (Ceres)\n"
         "  scan              a capture → measured spectral SVBRDF (.spax): HDR, calibration, geometry, fit\n"
         "  lights            light directions (and intensities) from a mirror sphere in dome images\n"
         "  fit-images        single-view multi-light images (dome, RTI) → normals and a material\n"
         "  fit-brdf          a measured BRDF (gonioreflectometer points, MERL table) → a fitted material\n"
         "  export            a material for another renderer: glTF 2.0 (mesh, textures, Ward as fitted GGX)\n"
         "  view              a static web page that relights the material spectrally (WebGL, three.js)\n"
         "  demo              builtin:tile → simulate → scan → audit → compare with the truth (report.json, index.html)\n"
         "  help [COMMAND]    this text, or COMMAND's --help (spax help scan, spax help color lab)\n"
         "  --version         the version\n";
}

}  // namespace spax::cli

namespace {

// Under mpirun, an error on one rank ends them all (the others would wait at the next barrier).
int fail(int code) {
  spax::cli::abort_ranks(code);
  return code;
}

// One command, by name (args[1]); an unknown name gets the overview and exit 2.
int run(const std::vector<std::string>& args) {
  if (args[1] == "color") return spax::cli::run_color(args);
  if (args[1] == "render") return spax::cli::run_render(args);
  if (args[1] == "audit") return spax::cli::run_audit(args);
  if (args[1] == "material") return spax::cli::run_material(args);
  if (args[1] == "info") return spax::cli::run_info(args);
  if (args[1] == "convert") return spax::cli::run_convert(args);
  if (args[1] == "patterns") return spax::cli::run_patterns(args);
  if (args[1] == "simulate") return spax::cli::run_simulate(args);
  if (args[1] == "capture") return spax::cli::run_capture(args);
  if (args[1] == "hdr") return spax::cli::run_hdr(args);
  if (args[1] == "geometry") return spax::cli::run_geometry(args);
  if (args[1] == "scan") return spax::cli::run_scan(args);
  if (args[1] == "calibrate") return spax::cli::run_calibrate(args);
  if (args[1] == "demo") return spax::cli::run_demo(args);
  if (args[1] == "fit-images") return spax::cli::run_fit_images(args);
  if (args[1] == "lights") return spax::cli::run_lights(args);
  if (args[1] == "export") return spax::cli::run_export(args);
  if (args[1] == "view") return spax::cli::run_view(args);
  if (args[1] == "fit-brdf") return spax::cli::run_fit_brdf(args);
  std::cerr << "spax: unknown command '" << args[1] << "'\n\n" << spax::cli::overview_help();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv, argv + argc);
  try {
    // Under mpirun only spax scan shares its work out; any other command would run N times over.
    if (spax::cli::launched_by_mpi() && !(args.size() > 1 && args[1] == "scan") && spax::cli::ranks().size > 1)
      throw spax::InputError("spax " + (args.size() > 1 ? args[1] : std::string()) +
                             ": only spax scan shares its work over MPI ranks (docs/cluster.md); run this command without mpirun");
    if (args.size() > 2 && args[1] == "help") {  // spax help COMMAND [SUBCOMMAND]: that command's --help
      std::vector<std::string> asked{args[0]};
      asked.insert(asked.end(), args.begin() + 2, args.end());
      asked.push_back("--help");
      return run(asked);
    }
    if (args.size() < 2 || args[1] == "help" || args[1] == "--help" || args[1] == "-h") {
      std::cout << spax::cli::overview_help();
      return args.size() < 2 ? 2 : 0;
    }
    if (args[1] == "--version" || args[1] == "version") {
      std::cout << "spax " << spax::version() << "\n";
      return 0;
    }
    return run(args);
  } catch (const spax::cli::OptionsRequested& listing) {
    for (const std::string& name : listing.names) std::cout << name << "\n";
    return 0;
  } catch (const spax::InputError& e) {
    std::cerr << std::string("spax: error: ") + e.what() + "\n";  // one write: under mpirun, ranks' lines stay whole
    return fail(2);
  } catch (const std::bad_alloc&) {
    std::cerr << "spax: error: out of memory\n";
    return fail(1);
  } catch (const std::exception& e) {
    std::cerr << std::string("spax: internal error: ") + e.what() + "\n";
    return fail(1);
  }
}
