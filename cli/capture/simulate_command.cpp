// `spax simulate` (the virtual scanner): a flat sample on builtin:tac7, or a whole object on
// builtin:dome or builtin:tac7's turntable, rendered frame by frame into a capture folder, one
// camera file at a time (memory holds one file's frames, whatever the capture's size).
#include <chrono>
#include <iostream>
#include <map>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/object_source.hpp"
#include "cli/progress.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/base/json.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "formats/geometry/mesh_file.hpp"
#include "formats/material/spax_material.hpp"
#include "render/device/device_tolerance.hpp"
#include "render/device/dome.hpp"
#include "render/device/rotlite.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/material/heightfield_surface.hpp"
#include "render/material/object_surface.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kSimulateHelp =
    "usage: spax simulate --material builtin:tile|FILE.spax --device builtin:tac7|MANIFEST.xml -o DIR\n"
    "                     [--resolution N] [--turntable-steps K] [--exposures N] [--shortest-exposure S] [--seed S]\n"
    "                     [--noise on|off] [--white-leds N] [--filtered-leds N] [--filters N] [--projector WxH|off] [--vignetting on|off]\n"
    "                     [--dark-frames on|off] [--material-resolution N] [--material-variant ward-gm|ward-duer|ward]\n"
    "                     [--markers on|off] [--device-tolerance MM,DEG[,FRACTION]] [--quiet]\n"
    "       spax simulate --material OBJECT --device builtin:dome|builtin:rotlite|builtin:tac7|MANIFEST.xml -o DIR\n"
    "                     [--cameras N] [--projector-positions N] [--arm-leds N] [--arm-angles N] [--material-resolution N]\n"
    "                     [--mesh-units U] [--mesh-size MM]\n"
    "                     [--mesh-up y|z] [--assign REGION=MODEL,...] (and the options above)\n\n"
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
    "(a factory file) and truth/manifest.xml the true one; it implies --markers on. DIR must not exist yet.\n\n"
    "An OBJECT (builtin:vase, builtin:sphere, a mesh file: see spax render --help) stands on z = 0\n"
    "centred on the axis; its truth is DIR/truth/mesh.ply (the true mesh, a region per face) and\n"
    "DIR/truth/regions.json (each region's model). builtin:dome: a hemisphere of --cameras cameras\n"
    "(default 15; 151 as the Bonn DOME) whose flashes are the lights, every camera under every flash in\n"
    "--exposures brackets (default 2), a 1024x768 Gray-code projector at --projector-positions positions\n"
    "(default 7: five 60 degree steps 15 degrees above the horizon, two at 70), --resolution 160, no\n"
    "turntable, a dark background; its volume is 160 mm across and 120 mm tall. builtin:rotlite: a\n"
    "turntable (--turntable-steps, default 8), two cameras either side of a 320x240 projector 400 mm\n"
    "away, an arm of --arm-leds white LEDs (default 6, 10 to 80 degrees) turned to --arm-angles positions\n"
    "(default 4), --resolution 160; its volume is 120 mm across and 100 mm tall. An object too large for\n"
    "the device is refused. --material-resolution is a built-in object's --resolution.\n";

// A count or a number from its option, when given.
void take_count(const Args& args, const char* option, std::uint32_t& value) {
  if (auto v = args.get(option)) value = static_cast<std::uint32_t>(parse_count(*v, option));
}
void take_real(const Args& args, const char* option, double& value) {
  if (auto v = args.get(option)) value = parse_real(*v, option);
}

// --projector WxH|off.
void parse_projector(const Args& args, bool& on, std::uint32_t& width, std::uint32_t& height) {
  const auto v = args.get("--projector");
  if (!v) return;
  if (*v == "off") {
    on = false;
  } else {
    const auto [w, h] = parse_size(*v, "--projector");
    width = static_cast<std::uint32_t>(w), height = static_cast<std::uint32_t>(h);
  }
}

// What every built-in device's options have: its cameras' resolution, brackets, projector and
// dark frames.
template <typename DeviceOptions>
void take_common(const Args& args, DeviceOptions& o) {
  take_count(args, "--resolution", o.resolution);
  take_count(args, "--exposures", o.exposures);
  take_real(args, "--shortest-exposure", o.shortest_exposure_s);
  parse_projector(args, o.projector, o.projector_width, o.projector_height);
  o.dark_frames = parse_on_off(args.get_or("--dark-frames", "on"), "--dark-frames");
}

Capture tac7_from_args(const Args& args) {
  Tac7Options o;
  take_count(args, "--turntable-steps", o.turntable_steps);
  take_count(args, "--white-leds", o.white_leds);
  take_count(args, "--filtered-leds", o.filtered_leds);
  take_count(args, "--filters", o.filters);
  o.vignetting = parse_on_off(args.get_or("--vignetting", "off"), "--vignetting");
  o.markers = parse_on_off(args.get_or("--markers", args.get("--device-tolerance") ? "on" : "off"), "--markers");
  if (o.markers) o.holder_mm = 200;  // room for the markers around builtin:tile's 120 mm
  take_common(args, o);
  return tac7_capture_plan(o);
}

Capture rotlite_from_args(const Args& args) {
  for (const char* option : {"--white-leds", "--filtered-leds", "--filters", "--vignetting", "--markers", "--cameras", "--projector-positions"})
    if (args.get(option)) throw InputError(std::string(option) + " does not apply to builtin:rotlite");
  RotliteOptions o;
  take_count(args, "--turntable-steps", o.turntable_steps);
  take_count(args, "--arm-leds", o.arm_leds);
  take_count(args, "--arm-angles", o.arm_angles);
  take_common(args, o);
  return rotlite_capture_plan(o);
}

Capture dome_from_args(const Args& args) {
  for (const char* option : {"--turntable-steps", "--white-leds", "--filtered-leds", "--vignetting", "--markers", "--arm-leds", "--arm-angles"})
    if (args.get(option)) throw InputError(std::string(option) + " does not apply to builtin:dome");
  DomeOptions o;
  take_count(args, "--cameras", o.cameras);
  take_count(args, "--filters", o.filters);
  take_count(args, "--projector-positions", o.projector_positions);
  take_common(args, o);
  return dome_capture_plan(o);
}

// An object must fit the device: a built-in object device's volume, or the holder of a
// turntable device (clear of its standards in the corners) and 150 mm of height under its cameras.
void check_object_fits(const Object& object, const Capture& capture) {
  const TriangleMesh::Box box = object.mesh->bounds();
  double reach = 0;  // the farthest vertex from the axis
  for (const Eigen::Vector3f& p : object.mesh->positions) reach = std::max(reach, std::hypot(double(p.x()), double(p.y())));
  const double height = box.high.z(), width = (box.high - box.low).x(), depth = (box.high - box.low).y();
  std::string limit;
  const auto volume = [&](const char* device, double diameter, double tall) {
    if (reach > 0.5 * diameter || height > tall) limit = std::string(device) + "'s volume, " + format_number(diameter) + " mm across and " + format_number(tall) + " mm tall";
  };
  if (capture.device == "builtin:dome") {
    volume("the dome", kDomeVolumeDiameterMm, kDomeVolumeHeightMm);
  } else if (capture.device == "builtin:rotlite") {
    volume("the rig", kRotliteVolumeDiameterMm, kRotliteVolumeHeightMm);
  } else if (capture.holder_mm > 0) {
    const double half = 0.5 * capture.holder_mm - 9;
    if (std::max({std::abs(box.low.x()), std::abs(box.high.x()), std::abs(box.low.y()), std::abs(box.high.y())}) > half || height > 150)
      limit = "the holder's " + format_number(2 * half) + " mm square (clear of its standards) and 150 mm of height";
  }
  if (!limit.empty())
    throw InputError(object.name + ": " + format_number(width) + " x " + format_number(depth) + " x " + format_number(height) +
                     " mm does not fit " + limit + " (--mesh-size scales a mesh)");
}

// Each region's model, for the truth folder: names, Ward lobe parameters and spectra.
std::string regions_json(const Object& object) {
  const auto* rep = dynamic_cast<const SvbrdfWard*>(object.appearance.get());
  if (!rep || object.texels != Object::Texels::PerRegion) throw InputError(object.name + ": only per-region objects can be simulated yet");
  const WavelengthGrid& grid = rep->grid();
  std::vector<double> nm;
  for (std::size_t k = 0; k < grid.count; ++k) nm.push_back(grid[k]);
  Json j;
  j.begin_object().key("object").value(object.name).key("model").value(std::string("lambert + ward ") + ward_variant_name(rep->variant()) + (rep->fresnel() ? " + schlick" : ""));
  j.key("nm").numbers(nm.data(), nm.size()).key("regions").begin_array();
  for (std::size_t r = 0; r < object.region_names.size(); ++r) {
    std::vector<double> kd(grid.count), ks(grid.count);
    for (std::size_t k = 0; k < grid.count; ++k) kd[k] = rep->kd[r * grid.count + k], ks[k] = rep->ks[r * grid.count + k];
    j.begin_object().key("name").value(object.region_names[r]).key("alpha_x").value(double(rep->alpha_x[r])).key("alpha_y").value(double(rep->alpha_y[r]));
    j.key("f0").value(double(rep->f0[r])).key("kd").numbers(kd.data(), kd.size()).key("ks").numbers(ks.data(), ks.size()).end_object();
  }
  j.end_array().end_object();
  return j.str() + "\n";
}

}  // namespace

int run_simulate(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {{"--material", true}, {"--device", true}, output_option("-o", OutputKind::NewFolder), {"--resolution", true},
                                   {"--turntable-steps", true}, {"--exposures", true}, {"--shortest-exposure", true}, {"--seed", true}, {"--noise", true},
                                   {"--material-resolution", true}, {"--quiet", false}, {"--white-leds", true}, {"--filtered-leds", true}, {"--filters", true},
                                   {"--projector", true}, {"--vignetting", true}, {"--dark-frames", true}, {"--material-variant", true}, {"--markers", true},
                                   {"--device-tolerance", true}, {"--cameras", true}, {"--projector-positions", true},
                                   {"--arm-leds", true}, {"--arm-angles", true}};
  for (const OptionSpec& o : object_options()) specs.push_back(o);
  const Args args(argv, 2, specs, "spax simulate");
  if (args.help()) return std::cout << kSimulateHelp, 0;
  const std::filesystem::path out = args.required("-o");
  const bool noise = parse_on_off(args.get_or("--noise", "on"), "--noise");

  const std::string device = args.get_or("--device", "builtin:tac7");
  Capture capture;
  if (device == "builtin:tac7") {
    for (const char* option : {"--cameras", "--projector-positions", "--arm-leds", "--arm-angles"})
      if (args.get(option)) throw InputError(std::string(option) + " does not apply to builtin:tac7");
    capture = tac7_from_args(args);
  } else if (device == "builtin:dome") {
    capture = dome_from_args(args);
  } else if (device == "builtin:rotlite") {
    capture = rotlite_from_args(args);
  } else {
    for (const char* option : {"--resolution", "--turntable-steps", "--exposures", "--shortest-exposure", "--white-leds", "--filtered-leds", "--filters", "--projector",
                               "--vignetting", "--dark-frames", "--markers", "--cameras", "--projector-positions", "--arm-leds", "--arm-angles"})
      if (args.get(option)) throw InputError(std::string(option) + " applies to a built-in device; a device file fixes it");
    capture = read_capture_manifest(device);
  }

  // The thing scanned: a flat sample's material or a whole object.
  const std::string material_name = args.required("--material");
  std::optional<Material> material;
  std::optional<Object> object;
  if (is_object_argument(material_name)) {
    if (args.get("--material-variant")) throw InputError("--material-variant applies to builtin:tile, not to " + material_name);
    object = load_object(material_name, args, "--material-resolution");
    check_object_fits(*object, capture);
  } else {
    reject_object_options(material_name, args);
    if (capture.holder_mm <= 0 || capture.device == "builtin:rotlite")
      throw InputError(device + " has no holder for a flat sample: give it an object (builtin:vase, a mesh file)");
    if (material_name.starts_with("builtin:")) {
      BuiltinOptions b;
      if (auto v = args.get("--material-resolution")) b.resolution = parse_count(*v, "--material-resolution");
      if (auto v = args.get("--material-variant")) b.variant = ward_variant_by_name(*v);
      material = builtin_material(material_name.substr(8), b);
    } else {
      material = read_spax(material_name);
      if (material->mesh) throw InputError(material_name + ": a scanned object (its texels lie on a mesh): spax simulate takes flat materials and OBJECT meshes so far");
    }
  }
  const std::unique_ptr<AppearanceSurface> surface =
      object ? std::unique_ptr<AppearanceSurface>(std::make_unique<ObjectSurface>(*object)) : std::make_unique<HeightfieldSurface>(*material);
  const Vec3 offset = object ? Vec3::Zero() : Vec3(0.5 * material->heightfield.extent_x(), 0.5 * material->heightfield.extent_y(), 0.0);

  SimulationOptions options;
  options.noise = noise;
  if (auto s = args.get("--seed")) options.seed = parse_count(*s, "--seed");
  // A device without reflectance standards in view (a dome, Rotlite) was calibrated beforehand
  // with a white standard: its manifest says what that measured.
  if (capture.standards.empty())
    for (CaptureCamera& c : capture.cameras) c.white_e_per_s = white_rate(options);
  // The frames come from the device as it is; manifest.xml describes it as drawn.
  const Capture nominal = capture;
  if (auto t = args.get("--device-tolerance")) capture = perturbed_device(nominal, parse_device_tolerance(*t), options.seed);

  // Built beside its destination and renamed at the end: no partial capture. One camera file at
  // a time: its frames rendered (in parallel), written, and let go.
  AtomicFolder folder(out);
  const std::filesystem::path& work = folder.path();
  std::vector<std::string> files;
  std::map<std::string, std::vector<std::size_t>> frames_of;
  for (std::size_t f = 0; f < capture.frames.size(); ++f) {
    const CaptureFrame& fr = capture.frames[f];
    std::vector<std::size_t>& list = frames_of[fr.file];
    if (list.empty()) files.push_back(fr.file);
    if (fr.subimage != list.size()) throw InputError("capture plan: frames of " + fr.file + " are not numbered 0, 1, 2, ... in order");
    list.push_back(f);
  }
  Progress progress("simulating " + std::to_string(capture.frames.size()) + " frames", args.flag("--quiet"));
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0;
  for (const std::string& file : files) {
    const std::vector<std::size_t>& indices = frames_of[file];
    options.progress = [&](double f) { progress.update((static_cast<double>(done) + f * static_cast<double>(indices.size())) / static_cast<double>(capture.frames.size())); };
    std::vector<std::vector<std::uint16_t>> frames = simulate_frames(*surface, offset, capture, indices, options);
    std::vector<Frame16> stack;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      const CaptureCamera& cam = capture_item(capture.cameras, capture.frames[indices[i]].camera, "camera");
      stack.push_back({cam.width, cam.height, std::move(frames[i])});
    }
    write_frame_stack(work / file, stack);
    done += indices.size();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (object) {
    std::filesystem::create_directory(work / "truth");
    write_file_atomically(work / "truth" / "mesh.ply", mesh_ply_bytes(*object->mesh, "spax simulate: the true mesh of " + object->name + " (mm)"));
    write_file_atomically(work / "truth" / "regions.json", regions_json(*object));
    capture.truth = "../truth/mesh.ply";
  } else {
    write_spax(work / "truth.spax", *material);
    capture.truth = "../truth.spax";
  }
  capture.frames_folder = "..";
  if (args.get("--device-tolerance")) {
    std::filesystem::create_directories(work / "truth");
    write_capture_manifest(work / "truth" / "manifest.xml", capture);
  }
  Capture manifest = args.get("--device-tolerance") ? nominal : capture;
  manifest.truth = object ? "truth/mesh.ply" : "truth.spax", manifest.frames_folder.clear();
  write_capture_manifest(work / "manifest.xml", manifest);
  folder.commit();
  if (!args.flag("--quiet"))
    std::cout << out.string() << ": " << capture.frames.size() << " frames from " << capture.cameras.size() << " cameras × "
              << capture.turntable_deg.size() << " turntable steps in " << format_number(seconds) << " s ("
              << format_number(1000 * seconds / static_cast<double>(capture.frames.size())) << " ms per frame)\n";
  return 0;
}

}  // namespace spax::cli
