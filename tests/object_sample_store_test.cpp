// The object sample store on the true vase in the dome, with frames of a known constant value:
// no sample sees through the mesh (checked by brute-force ray-triangle tests, not Embree), texels
// behind the handle take nothing from the cameras the handle hides them from but are sampled by
// the others, directions are the true ones in each texel's frame, and the tangent field
// (tangents_around_axis) runs around the vase and agrees across the atlas's seams; the comparison
// of a scanned object with its truth scores an exact scan zero and a known error as made; and a
// dome with no standard in view, scaled by its cameras' own calibration, reads a white sphere's albedo.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "fit/atlas/texture_atlas.hpp"
#include "fit/samples/object_sample_store.hpp"
#include "fit/scan/object_comparison.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "render/device/dome.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/material/region_models.hpp"
#include "render/device/virtual_scanner.hpp"
#include "render/surface/tangent_field.hpp"

using namespace spax;

namespace {

// Möller–Trumbore against every face: whether the segment from `origin` along unit `d` meets the
// mesh before `reach` (and which region it meets first).
struct BruteHit {
  bool hit = false;
  std::uint16_t region = 0;
};
BruteHit brute_force(const TriangleMesh& m, const Eigen::Vector3d& origin, const Eigen::Vector3d& d, double reach) {
  BruteHit out;
  double nearest = reach;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const Eigen::Vector3d a = m.positions[m.faces[f][0]].cast<double>(), b = m.positions[m.faces[f][1]].cast<double>(), c = m.positions[m.faces[f][2]].cast<double>();
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = e2.dot(q) / det;
    if (t > 1e-9 && t < nearest) nearest = t, out.hit = true, out.region = m.face_region.empty() ? 0 : m.face_region[f];
  }
  return out;
}

}  // namespace

TEST_CASE("object sample store: visibility by the mesh, behind the handle, directions in the texel's frame") {
  DomeOptions d;
  d.resolution = 96, d.cameras = 15;
  const Capture c = dome_capture_plan(d);
  BuiltinObjectOptions bo;
  bo.resolution = 48;
  const Object vase = builtin_object("vase", bo);
  const TriangleMesh& mesh = *vase.mesh;
  AtlasOptions ao;
  ao.pitch_mm = 2.0;
  const TextureAtlas atlas = build_atlas(mesh, ao);
  const AtlasSurface surface = atlas_surface(atlas);
  const MeshRayCaster caster(mesh);
  // A lit frame per camera under every fourth light, every pixel 0.5 with variance 1e-4.
  CaptureCalibration cal;
  std::vector<Eigen::Vector3d> lights;
  for (std::size_t l = 0; l < c.lights.size(); l += 4) {
    lights.push_back(c.lights[l].position);
    for (const CaptureCamera& cam : c.cameras) {
      CalibratedFrame f;
      f.camera = cam.id, f.light = c.lights[l].id, f.calibrated = true, f.width = cam.width, f.height = cam.height;
      f.value.assign(std::size_t(f.width) * f.height, 0.5f), f.variance.assign(f.value.size(), 1e-4f), f.flags.assign(f.value.size(), 0);
      cal.frames.push_back(std::move(f));
    }
  }
  ObjectSampleOptions so;  // the defaults: half a texel's depth tolerance, 1.5 texels' margin
  const SampleStore store = build_object_sample_store(c, cal, caster, surface, {}, 0, static_cast<std::size_t>(-1), so);
  REQUIRE(store.texels() == std::size_t{atlas.width} * atlas.height);
  const double lift = 0.5 * atlas.pitch_mm;

  std::size_t samples = 0, checked = 0, through_mesh = 0, wrong_direction = 0, sampled_texels = 0;
  for (std::size_t t = 0; t < store.texels(); ++t) {
    const auto s = store.of(t);
    if (s.empty()) continue;
    REQUIRE(surface.on_surface[t]);
    ++sampled_texels;
    const LocalFrame& frame = surface.frame[t];
    const Eigen::Vector3d p = surface.point[t];
    for (const Sample& x : s) {
      ++samples;
      // ωi is a light's true direction from the point, in the texel's frame; the value is the
      // frame's, with that light's distance fall-off undone.
      const Eigen::Vector3d wi = frame.to_world(x.wi.cast<double>());
      std::size_t nearest = 0;
      for (std::size_t l = 1; l < lights.size(); ++l)
        if ((wi - (lights[l] - p).normalized()).norm() < (wi - (lights[nearest] - p).normalized()).norm()) nearest = l;
      const Eigen::Vector3d light = lights[nearest];
      wrong_direction += (wi - (light - p).normalized()).norm() > 1e-5;
      wrong_direction += std::abs(x.value - 0.5 * std::pow((light - p).norm() / kReferenceDistanceMm, 2)) > 1e-4;
      wrong_direction += x.wi.z() < so.facing || x.wo.z() < so.facing;
      if (samples % 7) continue;  // every 7th sample's two rays against every face
      ++checked;
      const Eigen::Vector3d origin = p + lift * frame.normal;
      const Eigen::Vector3d wo = frame.to_world(x.wo.cast<double>());
      for (const Eigen::Vector3d& w : {wo, wi}) through_mesh += brute_force(mesh, origin, w, 1e4).hit;
    }
  }
  // The outer wall, the band, the rim and the handle face the dome's cameras and lights: most of
  // their texels are sampled (the foot's underside and the deep inside are not; 74 % here).
  const std::vector<AtlasTexel> where = atlas_texels(atlas);
  std::size_t outer = 0, outer_sampled = 0;
  for (std::size_t t = 0; t < store.texels(); ++t) {
    if (!surface.on_surface[t]) continue;
    const std::uint16_t region = atlas.mesh.face_region[where[t].face];
    if (region == 0 || region == 4) continue;
    ++outer, outer_sampled += !store.of(t).empty();
  }
  INFO(samples << " samples on " << sampled_texels << " texels (" << outer_sampled << " of " << outer << " on the outside); " << checked << " checked by brute force");
  CHECK(outer_sampled > outer * 2 / 3);
  CHECK(checked > 300);
  CHECK(through_mesh == 0);
  CHECK(wrong_direction == 0);

  // Texels facing a camera whose line of sight the handle blocks: none sampled by that camera,
  // most sampled by some other one.
  std::size_t hidden_pairs = 0, hidden_sampled = 0, hidden_texels_seen_elsewhere = 0, hidden_texels = 0;
  for (std::size_t t = 0; t < store.texels(); t += 3) {
    if (!surface.on_surface[t]) continue;
    const LocalFrame& frame = surface.frame[t];
    const Eigen::Vector3d origin = surface.point[t] + lift * frame.normal;
    bool hidden_here = false;
    for (const CaptureCamera& cam : c.cameras) {
      const Eigen::Vector3d to = cam.pose.translation - origin;
      const Eigen::Vector3d w = to.normalized();
      if (w.dot(frame.normal) < 0.3) continue;
      const BruteHit h = brute_force(mesh, origin, w, to.norm());
      if (!h.hit || h.region != 5) continue;  // the handle (VaseRegion::Handle)
      ++hidden_pairs, hidden_here = true;
      for (const Sample& x : store.of(t)) hidden_sampled += (frame.to_world(x.wo.cast<double>()) - w).norm() < 1e-4;
    }
    if (hidden_here) ++hidden_texels, hidden_texels_seen_elsewhere += !store.of(t).empty();
  }
  INFO(hidden_pairs << " (texel, camera) pairs behind the handle on " << hidden_texels << " texels");
  CHECK(hidden_pairs > 20);
  CHECK(hidden_sampled == 0);
  CHECK(hidden_texels_seen_elsewhere > hidden_texels / 2);
}

TEST_CASE("tangent field: around the vase's axis like the built-in one, and continuous across the atlas's seams") {
  BuiltinObjectOptions bo;
  bo.resolution = 64;
  const Object vase = builtin_object("vase", bo);
  TriangleMesh mesh = *vase.mesh;
  const std::vector<Eigen::Vector3f> truth = mesh.tangents;
  tangents_around_axis(mesh);
  std::vector<char> on_handle(mesh.positions.size(), 0);  // region 5: its built-in tangents run along it
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (mesh.face_region[f] == 5)
      for (std::uint32_t v : mesh.faces[f]) on_handle[v] = 1;
  std::size_t compared = 0, off = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Eigen::Vector3f n = mesh.normals[v];
    CHECK(std::abs(mesh.tangents[v].norm() - 1) < 1e-5f);
    CHECK(std::abs(mesh.tangents[v].dot(n)) < 1e-5f);
    // The revolved parts (not the handle, nor near the poles): the built-in tangent is the
    // circumference, the same up to sign.
    if (on_handle[v] || std::abs(n.z()) > 0.9f) continue;
    ++compared;
    off += std::abs(mesh.tangents[v].dot(truth[v])) < std::cos(1.0f * static_cast<float>(M_PI) / 180);
  }
  INFO(off << " of " << compared << " vertices off the circumference by more than 1 degree");
  CHECK(compared > 1000);
  CHECK(off == 0);

  // Through the atlas: every texel's tangent is the field's at its point (interpolated from the
  // vertices), and across seams — texels of two charts within 1.5 texels on the surface — the
  // normals agree and the tangents turn only as the circumference turns between the two points
  // (the handle, whose field blends toward the axis, aside).
  AtlasOptions ao;
  ao.pitch_mm = 1.5;
  const TextureAtlas atlas = build_atlas(mesh, ao);
  const AtlasSurface s = atlas_surface(atlas);
  const std::vector<AtlasTexel> texels = atlas_texels(atlas);
  auto around = [](const Eigen::Vector3d& p) { return Eigen::Vector3d(-p.y(), p.x(), 0).normalized(); };
  auto angle = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return std::acos(std::min(1.0, std::abs(u.dot(v)))) * 180 / M_PI; };
  std::vector<std::size_t> on;
  std::size_t off_field = 0;
  for (std::size_t t = 0; t < texels.size(); ++t) {
    if (!s.on_surface[t] || atlas.mesh.face_region[texels[t].face] == 5) continue;
    on.push_back(t);
    const Eigen::Vector3d n = s.frame[t].normal, c = around(s.point[t]);
    if (std::abs(n.z()) < 0.9) off_field += angle(s.frame[t].tangent, (c - c.dot(n) * n).normalized()) > 2;
  }
  CHECK(off_field <= on.size() / 100);
  std::size_t pairs = 0, jumps = 0;
  for (std::size_t i = 0; i < on.size(); i += 5) {
    const std::size_t a = on[i];
    for (std::size_t b : on) {
      if (atlas.face_chart[texels[a].face] == atlas.face_chart[texels[b].face]) continue;
      if ((s.point[a] - s.point[b]).norm() > 1.5 * ao.pitch_mm) continue;
      if (s.frame[a].normal.dot(s.frame[b].normal) < std::cos(30 * M_PI / 180)) continue;  // a crease, or the two sides of the rim
      ++pairs;
      jumps += angle(s.frame[a].tangent, s.frame[b].tangent) > angle(around(s.point[a]), around(s.point[b])) + 3;
    }
  }
  INFO(pairs << " texel pairs across seams; " << jumps << " whose tangents turn more than the circumference does (+3 degrees); " << off_field << " of " << on.size() << " texels off the field");
  CHECK(pairs > 50);
  CHECK(jumps <= pairs / 100);
}

TEST_CASE("object comparison: a scan that is the truth on its own atlas scores zero; a tilt and a turn are measured as made") {
  BuiltinObjectOptions bo;
  bo.resolution = 64;
  const Object truth = builtin_object("vase", bo);
  AtlasOptions ao;
  ao.pitch_mm = 1.5;
  const TextureAtlas atlas = build_atlas(*truth.mesh, ao);
  const std::vector<AtlasTexel> texels = atlas_texels(atlas);
  const auto& rep = dynamic_cast<const SvbrdfWard&>(*truth.appearance);
  const std::size_t n = texels.size(), bands = rep.grid().count;
  auto scan_with = [&](double tilt_deg, double turn_deg) {
    SvbrdfWard::Maps maps;
    maps.kd.resize(n * bands), maps.ks.resize(n * bands), maps.alpha_x.resize(n), maps.alpha_y.resize(n), maps.phi.resize(n), maps.f0.resize(n), maps.normal.resize(n);
    Material m;
    AuxiliaryMap flags{"fit_flag", "", std::vector<float>(n, 2.0f)};
    const double tilt = tilt_deg * M_PI / 180;
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t region = texels[t].face == UINT32_MAX ? 0 : atlas.mesh.face_region[texels[t].face];
      for (std::size_t k = 0; k < bands; ++k) maps.kd[t * bands + k] = rep.basis(region, 0, 0)[k], maps.ks[t * bands + k] = rep.basis(region, 0, 1)[k];
      maps.alpha_x[t] = rep.alpha_x[region], maps.alpha_y[t] = rep.alpha_y[region], maps.f0[t] = rep.f0[region];
      maps.phi[t] = static_cast<float>(rep.phi[region] + turn_deg * M_PI / 180);
      maps.normal[t] = Eigen::Vector3f(0, static_cast<float>(std::sin(tilt)), static_cast<float>(std::cos(tilt)));
      if (texels[t].face != UINT32_MAX) flags.values[t] = 0;
    }
    m.name = "ideal scan";
    m.heightfield = Heightfield(atlas.width, atlas.height, atlas.pitch_mm, std::vector<float>(n, 0.0f));
    m.representations.push_back(std::make_shared<SvbrdfWard>(atlas.width, atlas.height, rep.grid(), rep.variant(), rep.fresnel(), std::move(maps)));
    m.auxiliary.push_back(std::move(flags));
    m.mesh = std::make_shared<TriangleMesh>(atlas.mesh);
    return m;
  };
  const ObjectRecovery same = compare_object(scan_with(0, 0), truth);
  CHECK(same.far_texels == 0);
  CHECK(same.all.texels > 5000);
  CHECK(same.all.normal_deg_median < 0.05);
  CHECK(same.all.kd_de00_mean < 1e-3);
  CHECK(same.all.alpha_rel_median < 1e-6);
  CHECK(same.all.lobe_missing_fraction == 0);
  const auto rim = std::find_if(same.regions.begin(), same.regions.end(), [](const ObjectRecovery::Part& p) { return p.name == "rim"; });
  REQUIRE(rim != same.regions.end());
  CHECK(rim->anisotropic_texels == rim->texels);
  CHECK(rim->phi_deg_median < 0.1);
  const ObjectRecovery off = compare_object(scan_with(3, 10), truth);
  CHECK(off.all.normal_deg_median == Approx(3).margin(0.05));
  const auto rim_off = std::find_if(off.regions.begin(), off.regions.end(), [](const ObjectRecovery::Part& p) { return p.name == "rim"; });
  CHECK(rim_off->phi_deg_median == Approx(10).margin(0.5));
}

TEST_CASE("a dome with no standard in view, scaled by its cameras' own radiometric calibration: a matte white sphere's samples read its albedo") {
  DomeOptions d;
  d.resolution = 96, d.cameras = 6, d.exposures = 2, d.projector = false;
  Capture c = dome_capture_plan(d);
  REQUIRE(c.standards.empty());
  SimulationOptions sim;
  sim.noise = false;
  for (CaptureCamera& cam : c.cameras) cam.white_e_per_s = white_rate(sim);
  BuiltinObjectOptions bo;
  bo.resolution = 96;
  Object sphere = builtin_object("sphere", bo);
  sphere.appearance = per_region_appearance({&region_model("matte-white")});  // ρ = 0.8, no lobe
  const std::vector<std::vector<std::uint16_t>> frames = simulate_frames(sphere, c, sim);
  const CaptureCalibration cal = calibrate_capture(c, [&](std::size_t i) { return frames[i]; });
  std::size_t by_manifest = 0, lit = 0;
  for (const CalibratedFrame& f : cal.frames) lit += f.calibrated, by_manifest += f.calibrated && f.scale_from == "manifest";
  CHECK(lit > 0);
  CHECK(by_manifest == lit);
  AtlasOptions ao;
  ao.pitch_mm = 1.0;
  const TextureAtlas atlas = build_atlas(*sphere.mesh, ao);
  const MeshRayCaster caster(*sphere.mesh);
  const SampleStore store = build_object_sample_store(c, cal, caster, atlas_surface(atlas));
  // value = π f cos θi with the fall-off undone: ρ cos θi for a Lambertian surface.
  std::vector<double> ratio;
  for (const Sample& s : store.samples)
    if (s.wi.z() > 0.3) ratio.push_back(s.value / (0.8 * s.wi.z()));
  REQUIRE(ratio.size() > 1000);
  std::sort(ratio.begin(), ratio.end());
  INFO(ratio.size() << " samples; value / (rho cos) quantiles 5 %: " << ratio[ratio.size() / 20] << ", 50 %: " << ratio[ratio.size() / 2] << ", 95 %: " << ratio[ratio.size() * 19 / 20]);
  CHECK(ratio[ratio.size() / 2] == Approx(1).margin(0.01));
  CHECK(ratio[ratio.size() / 20] > 0.96);  // 0.974 when written: the 2 × 2 pixels mix curvature
  CHECK(ratio[ratio.size() * 19 / 20] < 1.02);
}
