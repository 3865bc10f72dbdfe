// `spax simulate` (the virtual scanner) and `spax capture check` (validate a capture folder).
#include <iostream>
#include <map>
#include <set>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/progress.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "formats/material/spax_material.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/device_tolerance.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kSimulateHelp =
    "usage: spax simulate --material builtin:tile|FILE.spax --device builtin:tac7|MANIFEST.xml -o DIR\n"
    "                     [--resolution N] [--turntable-steps K] [--exposures N] [--shortest-exposure S] [--seed S]\n"
    "                     [--noise on|off] [--white-leds N] [--filtered-leds N] [--filters N] [--projector WxH|off] [--vignetting on|off]\n"
    "                     [--dark-frames on|off] [--material-resolution N] [--material-variant ward-gm|ward-duer|ward]\n"
    "                     [--markers on|off] [--device-tolerance MM,DEG[,FRACTION]] [--quiet]\n\n"
    "Renders every frame of the device's plan from the material with the device's geometry, light\n"
    "and sensor model, and writes DIR/manifest.xml, one 16-bit multi-page TIFF per camera and\n"
    "turntable step, and DIR/truth.spax (the material that was simulated). --resolution is the\n"
    "cameras' (builtin:tac7, default 64); the white LEDs' brackets are --exposures times ×4 apart from\n"
    "--shortest-exposure (default 0.004 s; shorter keeps highlights unclipped). builtin:tac7 also takes one dark frame per view and\n"
    "exposure time (--dark-frames off to leave them out). --material-variant gives builtin:tile's\n"
    "lobes another Ward variant (default ward-gm). --markers on puts twelve ArUco markers (DICT_4X4_50)\n"
    "on a 200 mm holder around the sample for spax calibrate. --device-tolerance MM,DEG[,FRACTION]\n"
    "renders with a device as built, not as drawn: every camera's and the projector's position moved\n"
    "by up to MM, turned by up to DEG, focal lengths by up to FRACTION (default 0.01) and principal\n"
    "points by up to FRACTION of the width; the turntable axis tilted by up to DEG and moved by up to\n"
    "MM, its angles off by up to DEG/10 (seeded by --seed). manifest.xml then holds the nominal device\n"
    "(a factory file) and truth/manifest.xml the true one; it implies --markers on. DIR must not exist yet.\n";
const char* kCheckHelp =
    "usage: spax capture check DIR\n\n"
    "Reads DIR/manifest.xml and every frame it lists; reports every problem in one message (exit 2)\n"
    "or prints what the capture holds.\n";

}  // namespace

int run_simulate(const std::vector<std::string>& argv) {
  const Args args(argv, 2,
                  {{"--material", true}, {"--device", true}, output_option("-o", OutputKind::NewFolder), {"--resolution", true}, {"--turntable-steps", true},
                   {"--exposures", true}, {"--shortest-exposure", true}, {"--seed", true}, {"--noise", true}, {"--material-resolution", true}, {"--quiet", false},
                   {"--white-leds", true}, {"--filtered-leds", true}, {"--filters", true}, {"--projector", true}, {"--vignetting", true},
                   {"--dark-frames", true}, {"--material-variant", true}, {"--markers", true}, {"--device-tolerance", true}},
                  "spax simulate");
  if (args.help()) return std::cout << kSimulateHelp, 0;
  const std::filesystem::path out = args.required("-o");
  const std::string noise = args.get_or("--noise", "on");
  if (noise != "on" && noise != "off") throw InputError("--noise '" + noise + "': use on or off");

  const std::string device = args.get_or("--device", "builtin:tac7");
  Capture capture;
  if (device == "builtin:tac7") {
    Tac7Options o;
    if (auto v = args.get("--resolution")) o.resolution = static_cast<std::uint32_t>(parse_count(*v, "--resolution"));
    if (auto v = args.get("--turntable-steps")) o.turntable_steps = static_cast<std::uint32_t>(parse_count(*v, "--turntable-steps"));
    if (auto v = args.get("--exposures")) o.exposures = static_cast<std::uint32_t>(parse_count(*v, "--exposures"));
    if (auto v = args.get("--shortest-exposure")) o.shortest_exposure_s = parse_real(*v, "--shortest-exposure");
    if (auto v = args.get("--white-leds")) o.white_leds = static_cast<std::uint32_t>(parse_count(*v, "--white-leds"));
    if (auto v = args.get("--filtered-leds")) o.filtered_leds = static_cast<std::uint32_t>(parse_count(*v, "--filtered-leds"));
    if (auto v = args.get("--filters")) o.filters = static_cast<std::uint32_t>(parse_count(*v, "--filters"));
    if (auto v = args.get("--projector")) {
      if (*v == "off") {
        o.projector = false;
      } else {
        const auto [w, h] = parse_size(*v, "--projector");
        o.projector_width = static_cast<std::uint32_t>(w), o.projector_height = static_cast<std::uint32_t>(h);
      }
    }
    const std::string vignetting = args.get_or("--vignetting", "off");
    if (vignetting != "on" && vignetting != "off") throw InputError("--vignetting '" + vignetting + "': use on or off");
    o.vignetting = vignetting == "on";
    const std::string dark = args.get_or("--dark-frames", "on");
    if (dark != "on" && dark != "off") throw InputError("--dark-frames '" + dark + "': use on or off");
    o.dark_frames = dark == "on";
    const std::string markers = args.get_or("--markers", args.get("--device-tolerance") ? "on" : "off");
    if (markers != "on" && markers != "off") throw InputError("--markers '" + markers + "': use on or off");
    o.markers = markers == "on";
    if (o.markers) o.holder_mm = 200;  // room for the markers around builtin:tile's 120 mm
    capture = tac7_capture_plan(o);
  } else {
    for (const char* option : {"--resolution", "--turntable-steps", "--exposures", "--shortest-exposure", "--white-leds", "--filtered-leds", "--filters", "--projector",
                               "--vignetting", "--dark-frames", "--markers"})
      if (args.get(option)) throw InputError(std::string(option) + " applies to builtin:tac7; a device file fixes it");
    capture = read_capture_manifest(device);
  }
  const std::string material_name = args.required("--material");
  Material material;
  if (material_name.starts_with("builtin:")) {
    BuiltinOptions b;
    if (auto v = args.get("--material-resolution")) b.resolution = parse_count(*v, "--material-resolution");
    if (auto v = args.get("--material-variant")) b.variant = ward_variant_by_name(*v);
    material = builtin_material(material_name.substr(8), b);
  } else {
    material = read_spax(material_name);
  }
  SimulationOptions options;
  options.noise = noise == "on";
  if (auto s = args.get("--seed")) options.seed = parse_count(*s, "--seed");
  // The frames come from the device as it is; manifest.xml describes it as drawn.
  const Capture nominal = capture;
  if (auto t = args.get("--device-tolerance")) capture = perturbed_device(nominal, parse_device_tolerance(*t), options.seed);
  Progress progress("simulating " + std::to_string(capture.frames.size()) + " frames", args.flag("--quiet"));
  options.progress = [&](double f) { progress.update(f); };
  const auto frames = simulate_frames(material, capture, options);

  // Built beside its destination and renamed at the end: no partial capture.
  AtomicFolder folder(out);
  const std::filesystem::path& work = folder.path();
  std::map<std::string, std::vector<Frame16>> stacks;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const CaptureFrame& fr = capture.frames[f];
    std::vector<Frame16>& stack = stacks[fr.file];
    if (fr.subimage != stack.size()) throw InputError("capture plan: frames of " + fr.file + " are not numbered 0, 1, 2, ... in order");
    std::uint32_t w = 0, h = 0;
    for (const auto& cam : capture.cameras)
      if (cam.id == fr.camera) w = cam.width, h = cam.height;
    stack.push_back({w, h, frames[f]});
  }
  for (const auto& [file, stack] : stacks) write_frame_stack(work / file, stack);
  write_spax(work / "truth.spax", material);
  capture.truth = "../truth.spax";
  capture.frames_folder = "..";
  if (args.get("--device-tolerance")) {
    std::filesystem::create_directory(work / "truth");
    write_capture_manifest(work / "truth" / "manifest.xml", capture);
  }
  Capture manifest = args.get("--device-tolerance") ? nominal : capture;
  manifest.truth = "truth.spax", manifest.frames_folder.clear();
  write_capture_manifest(work / "manifest.xml", manifest);
  folder.commit();
  if (!args.flag("--quiet"))
    std::cout << out.string() << ": " << capture.frames.size() << " frames from " << capture.cameras.size() << " cameras × "
              << capture.turntable_deg.size() << " turntable steps\n";
  return 0;
}

int run_capture(const std::vector<std::string>& argv) {
  if (argv.size() < 3 || argv[2] != "check") throw InputError("spax capture: the subcommand is check (spax capture check DIR)");
  const Args args(argv, 3, {}, "spax capture check");
  if (args.help()) return std::cout << kCheckHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax capture check: give one capture folder");
  const std::filesystem::path dir = args.positional()[0];
  const Capture capture = read_capture_manifest(dir / "manifest.xml");
  std::vector<std::string> problems;
  std::map<std::string, std::size_t> pages;
  std::set<std::string> mis_sized;  // one report per file, not per page
  std::uintmax_t bytes = 0;
  for (const CaptureFrame& f : capture.frames) {
    const std::filesystem::path file = dir / f.file;
    if (!pages.count(f.file)) {
      try {
        pages[f.file] = frame_stack_pages(file);
        bytes += std::filesystem::file_size(file);
      } catch (const InputError& e) {
        problems.push_back(e.what());
        pages[f.file] = 0;
      }
    }
    if (pages[f.file] == 0) continue;
    if (f.subimage >= pages[f.file]) {
      problems.push_back(file.string() + ": frame page " + std::to_string(f.subimage) + " missing (the file has " + std::to_string(pages[f.file]) + ")");
      continue;
    }
    const Frame16 frame = read_frame(file, f.subimage);
    for (const auto& cam : capture.cameras)
      if (cam.id == f.camera && (frame.width != cam.width || frame.height != cam.height) && mis_sized.insert(f.file).second)
        problems.push_back(file.string() + " page " + std::to_string(f.subimage) + " (and any later ones): " + std::to_string(frame.width) +
                           "x" + std::to_string(frame.height) + ", but camera " + cam.id + " is " + std::to_string(cam.width) + "x" +
                           std::to_string(cam.height));
  }
  if (!capture.truth.empty() && !std::filesystem::exists(dir / capture.truth)) problems.push_back((dir / capture.truth).string() + ": missing");
  if (!problems.empty()) {
    std::string message = dir.string() + ": " + std::to_string(problems.size()) + (problems.size() == 1 ? " problem:" : " problems:");
    for (std::size_t i = 0; i < problems.size() && i < 50; ++i) message += "\n  " + problems[i];
    if (problems.size() > 50) message += "\n  ... and " + std::to_string(problems.size() - 50) + " more";
    throw InputError(message);
  }
  std::cout << dir.string() << ": " << capture.device << ", " << capture.cameras.size() << " cameras, " << capture.turntable_deg.size()
            << " turntable steps, " << capture.lights.size() << " lights, " << capture.filters.size() << " filters, "
            << (capture.projector ? "a projector, " : "") << capture.standards.size() << " standards; " << capture.frames.size()
            << " frames in " << pages.size() << " files (" << bytes << " bytes); all present and sized as their cameras\n";
  return 0;
}

}  // namespace spax::cli
