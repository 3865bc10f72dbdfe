// `spax geometry CAPTURE -o height.exr [--points points.ply] [--pitch MM] [--extent MM]`:
// structured light to a height raster in millimetres, with confidence and normals.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/number_arguments.hpp"
#include "cli/progress.hpp"
#include "cli/scan/calibration_report.hpp"
#include "fit/calibration/device_calibration.hpp"
#include "fit/calibration/structured_light_adjustment.hpp"
#include "fit/calibration/turntable_alignment.hpp"
#include "fit/atlas/texture_atlas.hpp"
#include "fit/scan/object_geometry.hpp"
#include "fit/geometry/cloud_comparison.hpp"
#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/geometry/poisson_mesh.hpp"
#include "formats/base/install_layout.hpp"
#include "render/device/capture_geometry.hpp"
#include "fit/geometry/height_comparison.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "formats/capture/frame_tiff.hpp"
#include "formats/base/json.hpp"
#include "formats/geometry/mesh_file.hpp"
#include "formats/geometry/ply.hpp"
#include "formats/images/image_output.hpp"
#include "formats/material/spax_material.hpp"
#include "formats/material/spectral_exr.hpp"
#include "formats/base/text_lines.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kGeometryHelp =
    "usage: spax geometry CAPTURE -o HEIGHT.exr [--points POINTS.ply] [--pitch MM] [--extent MM] [--no-calibrate] [--quiet]\n\n"
    "Decodes the Gray-code frames of every camera and turntable step (on HDR frames: a shadow mask\n"
    "from white and black, each bit from a pattern and its inverse, pixels with an uncertain bit\n"
    "left out), triangulates camera against projector rays into the holder frame, removes outliers,\n"
    "and grids the points Delaunay-linearly onto a square raster centred on the turntable axis\n"
    "(--pitch, default 1 mm; --extent, default the square inside the reflectance standards).\n"
    "HEIGHT.exr has channels height (mm above the holder), confidence (1 measured, falling across\n"
    "gaps, 0 filled from the nearest cell) and normal.x/y/z, with attributes spax:pitch_mm and\n"
    "spax:origin_mm. --points writes the cloud as binary PLY (x, y, z in mm; quality = ray gap).\n"
    "When the capture names its ground truth (a simulated one), the errors against it are printed.\n"
    "CAPTURE is a folder or a manifest file; a capture with holder markers is self-calibrated first\n"
    "(as spax calibrate; --no-calibrate trusts the manifest's geometry).\n\n"
    "       spax geometry CAPTURE [-o MESH.ply] [--points CLOUD.ply] [--report GEO.json] [--atlas ATLAS.png] [--pitch MM]\n"
    "                     [--depth N] [--triangles N] [--smooth MM] [--base on|off] [--no-calibrate] [--object] [--quiet]\n\n"
    "A whole object's capture (--object, or a capture whose truth is a mesh: spax simulate of an\n"
    "OBJECT): every (camera, turntable step, projector position) is decoded and triangulated into one\n"
    "cloud in the object's frame, outliers judged within each view (fragments kept where two views\n"
    "agree), each point moved onto the plane of its neighbours on its own side within --smooth MM\n"
    "(default 1; 0: none), written by --points with normals. -o MESH.ply: a watertight mesh by\n"
    "screened Poisson reconstruction (Open3D, --depth 8: 2^8 cells across; --triangles N decimates it\n"
    "to N by quadric error), its base closed on the plane the object stands on (--base off: not),\n"
    "its seen vertices' normals the cloud's, vertices no point is near flagged (PLY quality 1: closed\n"
    "over, not measured), with a texture atlas (PLY s, t): charts of bounded normal spread flattened\n"
    "by least-squares conformal maps and packed with gutters, a texel --pitch MM on the surface\n"
    "(default: the finest camera pixel's footprint on the object); --atlas writes its layout as a PNG.\n"
    "Against the capture's true mesh it reports accuracy (points to truth), completeness (the truth\n"
    "structured light can measure, to the nearest point), chamfer and F-score at 0.2 mm (the DTU\n"
    "benchmark's definitions), and the atlas's L2 stretch and use; --report writes them as JSON.\n"
    "With no holder markers in view the device is first adjusted to its own structured light: one\n"
    "bundle adjustment (Ceres) of points at a grid of projector pixels, each found to a fraction of a\n"
    "pixel in every camera that saw it, and of every camera's and projector position's pose and\n"
    "intrinsics, under priors of a 2 mm / 1° / 1 % tolerance; the manifest's geometry is kept when it\n"
    "explains the light as well (within 1.5x of the adjusted error), and --no-calibrate trusts it.\n"
    "On a turntable the axis and angles are then aligned to the steps' clouds (point-to-plane ICP)\n"
    "and the holder plane put on the turntable's top in the cloud. Nothing of known size is in\n"
    "view, so the object's position and size relative to the device\n"
    "(a similarity) rest on the nominal device; accuracy_aligned is the shape's error without it.\n";

// The atlas's layout as an image: each chart's texels in a colour of its own (darker where the
// mesh was closed over, not measured), the gutters and the unused space dark grey.
void write_atlas_image(const std::string& path, const TextureAtlas& atlas, const std::vector<float>& unseen) {
  const std::vector<AtlasTexel> texels = atlas_texels(atlas);
  std::vector<std::uint8_t> rgb(3 * texels.size(), 40);
  for (std::size_t i = 0; i < texels.size(); ++i) {
    if (texels[i].face == UINT32_MAX) continue;
    const double hue = std::fmod(0.618033988749895 * atlas.face_chart[texels[i].face], 1.0) * 6;
    const auto& face = atlas.mesh.faces[texels[i].face];
    const double shade = unseen[face[0]] + unseen[face[1]] + unseen[face[2]] > 0 ? 0.45 : 1.0;
    for (int c = 0; c < 3; ++c) {
      const double x = std::fmod(hue + 2.0 * (2 - c), 6.0);  // a hue wheel: one channel up, one down
      const double v = std::clamp(std::abs(x - 3) - 1, 0.0, 1.0);
      rgb[3 * i + static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(255 * shade * (0.35 + 0.65 * v)));
    }
  }
  write_png(path, atlas.width, atlas.height, rgb);
}

// A whole object: every view's points pooled into one cloud, compared with the true mesh.
int run_object_geometry(const Args& args, const std::filesystem::path& manifest, const Capture& nominal) {
  if (args.get("--extent")) throw InputError("--extent applies to a flat sample's height raster, not to a whole object");
  if (args.get("--atlas") && !args.get("-o")) throw InputError("--atlas: the atlas is the mesh's; give -o MESH.ply too");
  std::optional<double> pitch;
  if (auto v = args.get("--pitch")) {
    pitch = parse_real(*v, "--pitch");
    if (!(*pitch >= 0.01 && *pitch <= 10)) throw InputError("--pitch " + *v + ": an atlas texel of 0.01 to 10 mm");
  }
  if (!args.get("-o") && !args.get("--points")) throw InputError("spax geometry: give -o MESH.ply or --points CLOUD.ply for a whole object");
  PoissonOptions poisson;
  poisson.plugin = spax_plugin_folder() / "libspax_poisson.so";
  if (auto v = args.get("--base")) poisson.support_plane = parse_on_off(*v, "--base");
  if (auto v = args.get("--depth")) poisson.depth = static_cast<int>(parse_count(*v, "--depth"));
  if (auto v = args.get("--triangles")) {
    poisson.target_triangles = parse_count(*v, "--triangles");
    if (poisson.target_triangles < 100) throw InputError("--triangles " + *v + ": a mesh budget of at least 100 triangles");
  }
  const std::filesystem::path frames = frames_folder(manifest, nominal);
  auto read = [&](std::size_t i) { return read_capture_frame(frames, nominal, i); };
  ObjectGeometryOptions options;
  options.calibrate_device = !args.flag("--no-calibrate");
  options.poisson = poisson;
  options.mesh = args.get("-o").has_value();
  if (pitch) options.atlas.pitch_mm = *pitch;
  options.smooth_mm = args.get("--smooth") ? parse_real(*args.get("--smooth"), "--smooth") : 1.0;
  if (!(options.smooth_mm >= 0 && options.smooth_mm <= 10)) throw InputError("--smooth " + *args.get("--smooth") + ": give 0 (none) to 10 mm");
  Progress progress("geometry", args.flag("--quiet"));
  options.progress = [&](const std::string& stage, double f) {
    progress.set_label(stage);
    progress.update(f);
  };
  const std::optional<Capture> true_device = read_true_device(manifest);
  ObjectGeometry object;
  try {
    object = reconstruct_object(nominal, read, options);
  } catch (const InputError& e) {
    throw InputError(manifest.string() + ": " + e.what());
  }
  const Capture& capture = object.capture;
  const GeometryResult& g = object.cloud;
  const std::vector<Eigen::Vector3f>& normals = object.normals;
  const std::optional<DeviceCalibration>& device = object.device;
  const std::optional<StructuredLightAdjustment>& adjusted = object.adjusted;
  const std::optional<TurntableAlignment>& turntable = object.turntable;
  const std::optional<PoissonMesh>& mesh = object.mesh;
  const std::optional<TextureAtlas>& atlas = object.atlas;
  const double mesh_seconds = object.mesh_seconds, atlas_seconds = object.atlas_seconds;
  std::optional<CloudComparison> truth, mesh_truth;
  const std::filesystem::path truth_file = manifest.parent_path() / capture.truth;
  if (!capture.truth.empty() && capture.truth.ends_with(".ply") && std::filesystem::exists(truth_file)) {
    // The truth was written in the object's frame (spax simulate): read as written, not re-placed.
    MeshReadOptions as_written;
    as_written.keep_placement = true;
    const TriangleMesh true_mesh = read_mesh(truth_file, as_written).mesh;
    truth = compare_cloud(g.points, true_mesh, capture, &normals);
    if (mesh) mesh_truth = compare_mesh(mesh->mesh, &mesh->unseen, true_mesh, capture);
  }
  TriangleMesh cloud;  // points with normals, no faces
  for (const SurfacePoint& p : g.points) cloud.positions.push_back(p.position.cast<float>());
  cloud.normals = normals;
  std::optional<AtomicOutput> report;
  if (auto r = args.get("--report")) report.emplace(*r);
  if (auto p = args.get("--points")) write_file_atomically(*p, mesh_ply_bytes(cloud, "spax geometry of " + manifest.parent_path().string() + ", object frame, mm"));
  if (atlas) {
    std::vector<float> quality;
    for (std::uint32_t v : atlas->source_vertex) quality.push_back(mesh->unseen[v]);
    if (auto a = args.get("--atlas")) write_atlas_image(*a, *atlas, quality);
    write_file_atomically(*args.get("-o"), mesh_ply_bytes(atlas->mesh, "spax geometry (screened Poisson) of " + manifest.parent_path().string() +
                                                                           ", object frame, mm; s, t: the atlas, " + std::to_string(atlas->width) + " x " +
                                                                           std::to_string(atlas->height) + " texels of " + format_number(atlas->pitch_mm) +
                                                                           " mm; quality 1: unseen", &quality));
  }
  if (report) {
    Json j;
    j.begin_object().key("points").value(static_cast<double>(g.points.size())).key("outliers").value(static_cast<double>(g.outliers));
    j.key("views").begin_array();
    for (const auto& v : g.views)
      j.begin_object().key("camera").value(v.camera).key("step").value(static_cast<double>(v.step)).key("projector_position").value(static_cast<double>(v.projector_position))
          .key("decoded").value(static_cast<double>(v.decoded)).key("points").value(static_cast<double>(v.points)).end_object();
    j.end_array();
    auto comparison = [&](const char* key, const CloudComparison& c) {
      auto stats = [&](const char* name, const DistanceStats& d) {
        j.key(name).begin_object().key("mean_mm").value(d.mean).key("median_mm").value(d.median).key("rmse_mm").value(d.rmse).key("within_threshold").value(d.within)
            .key("count").value(static_cast<double>(d.count)).end_object();
      };
      j.key(key).begin_object().key("threshold_mm").value(c.threshold_mm);
      stats("accuracy", c.accuracy);
      stats("accuracy_aligned", c.accuracy_aligned);
      j.key("aligned").begin_object().key("scale").value(c.aligned_scale).key("rotation_deg").value(c.aligned_rotation_deg).key("shift_mm").value(c.aligned_shift_mm).end_object();
      stats("completeness", c.completeness);
      stats("completeness_seen", c.completeness_seen);
      j.key("chamfer_mm").value(c.chamfer_mm).key("f_score").value(c.f_score).key("measurable_area_mm2").value(c.measurable_area_mm2).key("seen_area_mm2").value(c.seen_area_mm2)
          .key("area_mm2").value(c.area_mm2).key("median_normal_deg").value(c.median_normal_deg)
          .key("normals_within_1deg").value(c.normals_within_1deg).end_object();
    };
    if (truth) comparison("truth", *truth);
    if (mesh) {
      std::size_t unseen = 0;
      for (std::uint8_t u : mesh->unseen) unseen += u;
      j.key("mesh").begin_object().key("vertices").value(static_cast<double>(mesh->mesh.positions.size())).key("faces").value(static_cast<double>(mesh->mesh.faces.size())).key("area_mm2").value(mesh->mesh.surface_area())
          .key("closed").value(mesh->closed).key("unseen_vertices").value(static_cast<double>(unseen))
          .key("unseen_mm").value(mesh->unseen_mm).key("depth").value(poisson.depth).key("base_points").value(static_cast<double>(mesh->base_points)).key("octree_scale").value(mesh->scale)
          .key("seconds").value(mesh_seconds).end_object();
    }
    if (mesh_truth) comparison("mesh_truth", *mesh_truth);
    if (atlas) {
      j.key("atlas").begin_object().key("width").value(static_cast<double>(atlas->width)).key("height").value(static_cast<double>(atlas->height)).key("pitch_mm").value(atlas->pitch_mm)
          .key("charts").value(static_cast<double>(atlas->charts)).key("texels").value(static_cast<double>(atlas->texels)).key("utilisation").value(atlas->utilisation)
          .key("l2_stretch").value(atlas->l2_stretch).key("max_stretch").value(atlas->max_stretch).key("overlapping_texels").value(static_cast<double>(atlas->overlapping_texels))
          .key("seconds").value(atlas_seconds).end_object();
    }
    if (device) {
      j.key("device_calibration");
      calibration_report_json(j, *device, nominal, true_device);
    }
    if (adjusted) {
      j.key("device_adjustment");
      adjustment_report_json(j, *adjusted, nominal, true_device);
    }
    if (turntable) {
      j.key("turntable_alignment");
      turntable_report_json(j, *turntable, nominal, true_device);
    }
    j.key("views_seconds").value(g.views_seconds).key("cloud_seconds").value(g.cloud_seconds).end_object();
    std::ofstream file(report->temporary(), std::ios::binary);
    file << j.str() << "\n";
    if (!file) throw InputError(*args.get("--report") + ": cannot write");
    report->commit();
  }
  if (!args.flag("--quiet")) {
    std::size_t decoded = 0;
    for (const auto& v : g.views) decoded += v.decoded;
    if (device) print_calibration_summary(*device, nominal, true_device);
    if (adjusted) print_adjustment_summary(*adjusted, nominal, true_device);
    if (turntable) print_turntable_summary(*turntable, nominal, true_device);
    std::printf("%zu views: %zu pixels decoded; %zu points in the object's frame (%zu outliers removed)\n", g.views.size(), decoded, g.points.size(), g.outliers);
    if (truth)
      std::printf("against %s: accuracy mean %s mm (median %s, RMSE %s); completeness %s %% within %s mm of the %s mm² structured light can "
                  "measure (%s %% of the %s mm² some camera saw); chamfer %s mm, F-score %s\n",
                  capture.truth.c_str(), format_fixed(truth->accuracy.mean, 4).c_str(), format_fixed(truth->accuracy.median, 4).c_str(),
                  format_fixed(truth->accuracy.rmse, 4).c_str(), format_fixed(100 * truth->completeness.within, 1).c_str(),
                  format_fixed(truth->threshold_mm, 2).c_str(), format_fixed(truth->measurable_area_mm2, 0).c_str(),
                  format_fixed(100 * truth->completeness_seen.within, 1).c_str(), format_fixed(truth->seen_area_mm2, 0).c_str(), format_fixed(truth->chamfer_mm, 4).c_str(),
                  format_fixed(truth->f_score, 3).c_str());
    if (truth) std::printf("normals: median %s° from the truth's, %s %% within 1°\n", format_fixed(truth->median_normal_deg, 2).c_str(),
                           format_fixed(100 * truth->normals_within_1deg, 1).c_str());
    if (mesh) std::printf("mesh: %zu vertices, %zu faces (%s) in %s\n", mesh->mesh.positions.size(), mesh->mesh.faces.size(),
                          mesh->closed ? "closed: every edge in two faces" : "not closed", args.get("-o")->c_str());
    if (atlas)
      std::printf("atlas: %u charts in %u x %u texels of %s mm, %s %% used (%zu texels on the surface), L2 stretch %s\n", atlas->charts, atlas->width, atlas->height,
                  format_number(atlas->pitch_mm).c_str(), format_fixed(100 * atlas->utilisation, 1).c_str(), atlas->texels, format_fixed(atlas->l2_stretch, 3).c_str());
    if (mesh_truth)
      std::printf("mesh against the truth: accuracy mean %s mm (median %s); completeness %s %% within %s mm (median %s mm); F-score %s; normals median %s°\n",
                  format_fixed(mesh_truth->accuracy.mean, 4).c_str(), format_fixed(mesh_truth->accuracy.median, 4).c_str(),
                  format_fixed(100 * mesh_truth->completeness.within, 1).c_str(), format_fixed(mesh_truth->threshold_mm, 2).c_str(),
                  format_fixed(mesh_truth->completeness.median, 4).c_str(), format_fixed(mesh_truth->f_score, 3).c_str(),
                  format_fixed(mesh_truth->median_normal_deg, 2).c_str());
    if (mesh_truth && adjusted)
      std::printf("  the shape alone (the mesh moved onto the truth by the best similarity: scale %s, %s°, %s mm): accuracy mean %s mm (median %s)\n",
                  format_fixed(mesh_truth->aligned_scale, 5).c_str(), format_fixed(mesh_truth->aligned_rotation_deg, 3).c_str(),
                  format_fixed(mesh_truth->aligned_shift_mm, 3).c_str(), format_fixed(mesh_truth->accuracy_aligned.mean, 4).c_str(),
                  format_fixed(mesh_truth->accuracy_aligned.median, 4).c_str());
  }
  return 0;
}

}  // namespace

int run_geometry(const std::vector<std::string>& argv) {
  const Args args(argv, 2,
                  {output_option("-o", OutputKind::File), output_option("--points", OutputKind::File), output_option("--report", OutputKind::File), {"--pitch", true},
                   {"--extent", true}, {"--no-calibrate", false}, {"--object", false}, {"--depth", true}, {"--triangles", true}, {"--smooth", true}, {"--base", true}, {"--atlas", true}, {"--quiet", false}},
                  "spax geometry");
  if (args.help()) return std::cout << kGeometryHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax geometry: give one capture folder (spax geometry CAPTURE -o HEIGHT.exr)");
  const std::filesystem::path in = args.positional()[0];
  const std::filesystem::path manifest = manifest_path(in);
  const Capture nominal = read_capture_manifest(manifest);
  if (args.flag("--object") || nominal.truth.ends_with(".ply")) return run_object_geometry(args, manifest, nominal);
  for (const char* option : {"--report", "--depth", "--triangles", "--smooth", "--base", "--atlas"})
    if (args.get(option)) throw InputError(std::string(option) + " applies to a whole object's geometry (--object)");
  const std::filesystem::path out = args.required("-o");
  GeometryOptions o;
  if (auto v = args.get("--pitch")) o.pitch_mm = parse_real(*v, "--pitch");
  if (auto v = args.get("--extent")) o.extent_mm = parse_real(*v, "--extent");
  if (!(o.pitch_mm > 0)) throw InputError("--pitch " + format_number(o.pitch_mm) + ": must be positive");
  const std::filesystem::path frames = frames_folder(manifest, nominal);
  auto read = [&](std::size_t i) { return read_capture_frame(frames, nominal, i); };
  Progress progress("structured light", args.flag("--quiet"));
  std::optional<DeviceCalibration> device;
  if (!nominal.markers.empty() && !args.flag("--no-calibrate")) device = calibrate_device(nominal, read);
  const Capture& capture = device ? device->capture : nominal;
  const GeometryResult g = reconstruct_geometry(capture, read, o);
  const HeightRaster& r = g.raster;

  // Both outputs are staged; the PLY is committed only once the EXR is in place.
  std::optional<AtomicOutput> ply;
  if (auto p = args.get("--points")) {
    ply.emplace(*p);
    std::vector<PlyPoint> points;
    for (const SurfacePoint& s : g.points) points.push_back({s.position.cast<float>(), s.gap_mm});
    std::ofstream file(ply->temporary(), std::ios::binary);
    const std::string bytes = ply_bytes(points, "spax geometry of " + in.string() + ", holder frame, mm");
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!file) throw InputError(*p + ": cannot write");
  }
  const std::vector<float> normals = raster_normals(r);
  ChannelImage image{r.width, r.height, {"height", "confidence", "normal.x", "normal.y", "normal.z"}, std::vector<float>(r.width * r.height * 5)};
  for (std::size_t i = 0; i < r.width * r.height; ++i) {
    image.values[5 * i] = r.height_mm[i], image.values[5 * i + 1] = r.confidence[i];
    for (int k = 0; k < 3; ++k) image.values[5 * i + 2 + static_cast<std::size_t>(k)] = normals[3 * i + static_cast<std::size_t>(k)];
  }
  image.attributes = {{"spax:pitch_mm", detail::shortest_number(r.pitch_mm)},
                      {"spax:origin_mm", detail::shortest_number(r.origin_x_mm) + " " + detail::shortest_number(r.origin_y_mm)},
                      {"spax:rows", "row 0 at the smallest y"}};
  write_channel_exr(out, image);
  if (ply) ply->commit();

  if (!args.flag("--quiet")) {
    std::size_t decoded = 0, shadowed = 0, uncertain = 0;
    for (const auto& v : g.views) decoded += v.decoded, shadowed += v.shadowed, uncertain += v.uncertain;
    std::printf("%zu views: %zu pixels decoded, %zu shadowed, %zu with an uncertain bit; %zu points (%zu outliers removed)\n", g.views.size(),
                decoded, shadowed, uncertain, g.points.size(), g.outliers);
    std::printf("height raster %zux%zu at %s mm in %s\n", r.width, r.height, format_fixed(r.pitch_mm, 3).c_str(), out.string().c_str());
    if (device)
      std::printf("device calibrated: marker RMS %.3f px (%.2f px with the manifest's geometry)\n", device->marker_rms_px, device->marker_rms_nominal_px);
    if (!capture.truth.empty() && std::filesystem::exists(manifest.parent_path() / capture.truth)) {
      const HeightComparison e = compare_heights(r, read_spax(manifest.parent_path() / capture.truth).heightfield);
      std::printf("against %s: height RMSE %s mm (median |error| %s mm), median normal error %s° over %zu cells\n", capture.truth.c_str(),
                  format_fixed(e.rmse_mm, 4).c_str(), format_fixed(e.median_abs_mm, 4).c_str(), format_fixed(e.median_normal_deg, 2).c_str(), e.cells);
    }
  }
  return 0;
}

}  // namespace spax::cli
