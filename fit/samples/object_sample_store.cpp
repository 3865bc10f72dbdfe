#include "fit/samples/object_sample_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {

AtlasSurface atlas_surface(const TextureAtlas& atlas) {
  const TriangleMesh& mesh = atlas.mesh;
  if (mesh.normals.size() != mesh.positions.size() || mesh.tangents.size() != mesh.positions.size())
    throw std::invalid_argument("atlas_surface: the atlas mesh needs normals and tangents");
  AtlasSurface s;
  s.width = atlas.width, s.height = atlas.height, s.pitch_mm = atlas.pitch_mm;
  const std::vector<AtlasTexel> texels = atlas_texels(atlas);
  s.point.assign(texels.size(), Eigen::Vector3d::Zero());
  s.frame.assign(texels.size(), LocalFrame::from_normal(Vec3::UnitZ()));
  s.on_surface.assign(texels.size(), 0);
  for (std::size_t i = 0; i < texels.size(); ++i) {
    const AtlasTexel& t = texels[i];
    if (t.face == UINT32_MAX) continue;
    const auto& face = mesh.faces[t.face];
    s.point[i] = interpolate(mesh.positions, face, t.b1, t.b2).cast<double>();
    const Vec3 normal = interpolate(mesh.normals, face, t.b1, t.b2).cast<double>();
    if (!(normal.norm() > 1e-9)) continue;
    s.frame[i] = LocalFrame::from_normal(normal.normalized(), interpolate(mesh.tangents, face, t.b1, t.b2).cast<double>());
    s.on_surface[i] = 1;
  }
  return s;
}

AtlasSurface atlas_surface(const TriangleMesh& mesh, std::size_t width, std::size_t height, double pitch_mm) {
  TextureAtlas atlas;
  atlas.mesh = mesh, atlas.width = static_cast<std::uint32_t>(width), atlas.height = static_cast<std::uint32_t>(height), atlas.pitch_mm = pitch_mm;
  atlas.face_chart.assign(mesh.faces.size(), 0);  // one chart: no overlaps to count
  return atlas_surface(atlas);
}

SampleStore build_object_sample_store(const Capture& c, const CaptureCalibration& cal, const MeshRayCaster& mesh, const AtlasSurface& s,
                                      const std::function<bool(const CalibratedFrame&)>& use, std::size_t row_begin, std::size_t row_end,
                                      const ObjectSampleOptions& o) {
  row_end = std::min(row_end, s.height);
  if (row_begin >= row_end) throw std::invalid_argument("build_object_sample_store: an empty row range");
  const std::size_t first = row_begin * s.width, texels = (row_end - row_begin) * s.width;
  const double tolerance = o.depth_tolerance_mm > 0 ? o.depth_tolerance_mm : 0.5 * s.pitch_mm;
  const double margin = o.margin_mm > 0 ? o.margin_mm : 1.5 * s.pitch_mm;
  // Per texel of the tile, toward one device point: clear or not, the direction in the texel's
  // frame, the distance.
  struct Toward {
    std::vector<char> clear;
    std::vector<Eigen::Vector3f> local;
    std::vector<float> distance;
  };
  // A light reaches the texel when rays toward it from the texel, lifted by the depth tolerance,
  // and from four points `margin` around it meet no face. A camera sees it when its rays toward
  // those points (the four stretched by 1 / cos θo along the view's azimuth, as its pixels'
  // footprint is) first meet the mesh within the depth tolerance and half their offset of them:
  // so nothing stands in front and the footprint stays on this part of the surface, not past a
  // silhouette (a grazing view of the lower body mixed in the background and the foot).
  auto compute_toward = [&](const Eigen::Vector3d& source, bool camera) {
    Toward to{std::vector<char>(texels, 0), std::vector<Eigen::Vector3f>(texels), std::vector<float>(texels)};
    parallel_for(texels, [&](std::size_t b, std::size_t e) {
      for (std::size_t t = b; t < e; ++t) {
        const std::size_t i = first + t;
        if (!s.on_surface[i]) continue;
        const LocalFrame& f = s.frame[i];
        const Eigen::Vector3d d = source - s.point[i];
        const double distance = d.norm();
        const Eigen::Vector3d w = d / distance;
        to.local[t] = f.to_local(w).cast<float>(), to.distance[t] = static_cast<float>(distance);
        const double cos_theta = w.dot(f.normal);
        if (cos_theta < o.facing) continue;
        Eigen::Vector3d along = f.tangent, across = f.bitangent;
        double stretch = 1;
        if (camera) {
          const Eigen::Vector3d azimuth = w - cos_theta * f.normal;
          if (azimuth.norm() > 1e-6) along = azimuth.normalized(), across = f.normal.cross(along);
          stretch = 1 / cos_theta;
        }
        const Eigen::Vector3d around[5] = {Eigen::Vector3d::Zero(), margin * stretch * along, -margin * stretch * along, margin * across, -margin * across};
        bool clear = true;
        for (int k = 0; k < 5 && clear; ++k) {
          const Eigen::Vector3d point = s.point[i] + around[k];
          if (camera) {
            const Eigen::Vector3d ray = point - source;
            const double reach = ray.norm();
            const std::optional<MeshHit> hit = mesh.intersect({source, ray / reach}, 0.0, reach + 10 * tolerance + around[k].norm());
            clear = hit && (hit->position - point).norm() < tolerance + 0.5 * around[k].norm();
          } else {
            const Eigen::Vector3d origin = point + tolerance * f.normal;
            const Eigen::Vector3d to_source = source - origin;
            const double reach = to_source.norm();
            clear = !mesh.occluded({origin, to_source / reach}, 0.0, reach);
          }
        }
        to.clear[t] = clear;
      }
    });
    return to;
  };

  SampleStore store;
  store.width = s.width, store.height = row_end - row_begin;
  const LitFrames frames = lit_frames(c, cal, use, store.bands);
  std::vector<Toward> toward;  // per source: clear or not, computed once
  for (std::size_t k = 0; k < frames.sources.size(); ++k) toward.push_back(compute_toward(frames.sources[k], frames.camera_source[k]));
  // A texel of an object faces about a quarter of the views and lights: room for that many.
  sample_lit_frames(frames, texels, frames.frames.size() / 4, [&](const LitFrame& lf, const FramePixels& px, std::size_t t) -> std::optional<Sample> {
    const Toward &view = toward[lf.view], &lit = toward[lf.light];
    if (!view.clear[t] || !lit.clear[t]) return std::nullopt;
    const std::optional<Eigen::Vector2d> pixel = project_to_camera(*lf.camera, s.point[first + t], lf.step);
    if (!pixel) return std::nullopt;
    const std::optional<PixelValue> sample = bilinear_pixel(px, lf.frame->width, lf.frame->height, *pixel);
    if (!sample) return std::nullopt;
    return lit_sample(lit.local[t], view.local[t], *sample, lit.distance[t], lf.band);
  }, store);
  return store;
}

}  // namespace spax
