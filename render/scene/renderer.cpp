#include "render/scene/renderer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "render/scene/pixel_samples.hpp"
#include "render/material/heightfield_surface.hpp"
#include "render/material/object_surface.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/parallel.hpp"
#include "spectral/reflectance_rgb.hpp"

namespace spax {
namespace {

// One distinct light SPD on the material grid: per band XYZ weights Ŝ x̄ Δλ with Σ Ŝ ȳ Δλ = 1.
struct SpdWeights {
  std::vector<double> spd;
  std::vector<Eigen::Vector3d> band_xyz;
  Eigen::Vector3d white = Eigen::Vector3d::Zero();
};

SpdWeights spd_weights(const SampledSpectrum& spd, const WavelengthGrid& grid, const Observer& observer) {
  SpdWeights w;
  double y = 0;
  for (std::size_t k = 0; k < grid.count; ++k) {
    const double s = spd.at(grid[k], Extrapolation::Zero);
    w.spd.push_back(s);
    y += s * observer.ybar.at(grid[k], Extrapolation::Zero) * grid.step;
  }
  if (!(y > 0)) throw InputError("light SPD '" + spd.name + "' has no luminance over " + grid.to_string() + " nm");
  for (std::size_t k = 0; k < grid.count; ++k) {
    w.spd[k] /= y;
    const double l = grid[k];
    const Eigen::Vector3d xyz = w.spd[k] * grid.step *
                                Eigen::Vector3d(observer.xbar.at(l, Extrapolation::Zero), observer.ybar.at(l, Extrapolation::Zero),
                                                observer.zbar.at(l, Extrapolation::Zero));
    w.band_xyz.push_back(xyz);
    w.white += xyz;
  }
  return w;
}

struct LightSample {
  Vec3 direction;  // toward the light, unit
  double irradiance;
  double distance;
};

LightSample sample_light(const Light& light, const Vec3& p) {
  if (light.kind == Light::Kind::Directional) return {light.direction.normalized(), light.intensity, INFINITY};
  const Vec3 d = light.position - p;
  const double r = d.norm();
  return {d / r, light.intensity / (r * r), r};
}

}  // namespace

std::vector<Eigen::Vector3f> texel_triples(const Representation& rep, const std::vector<SampledSpectrum>& lights, const RenderOptions& options) {
  const Observer& observer = options.observer ? *options.observer : Observer::cie1931();
  const RgbSpace& space = options.rgb_space ? *options.rgb_space : RgbSpace::by_name("srgb");
  const WavelengthGrid& grid = rep.grid();
  const std::size_t bands = grid.count, nb = rep.basis_count(), texels = rep.width() * rep.height();
  std::vector<SpdWeights> spds;
  for (const SampledSpectrum& l : lights) spds.push_back(spd_weights(l, grid, observer));
  std::vector<Eigen::Vector3f> triples(spds.size() * texels * nb);
  // Each triple is a 3 × bands matrix times the basis spectrum: as float matrices, Eigen
  // vectorises the products. RGB mode: the material's RGB per basis spectrum, then (material ⊙
  // light) back to XYZ, the same linear map an RGB pipeline applies at the end.
  using Weights = Eigen::Matrix<float, 3, Eigen::Dynamic>;
  std::vector<Weights> spectral(spds.size(), Weights(3, static_cast<Eigen::Index>(bands)));
  for (std::size_t s = 0; s < spds.size(); ++s)
    for (std::size_t k = 0; k < bands; ++k) spectral[s].col(static_cast<Eigen::Index>(k)) = spds[s].band_xyz[k].cast<float>();
  std::vector<Eigen::Vector3d> light_rgb;
  for (const auto& sw : spds) light_rgb.push_back(space.from_xyz * sw.white);
  Weights material_rgb(3, static_cast<Eigen::Index>(bands));
  if (options.mode == RenderMode::Rgb) {
    if (options.rgb_method == RgbMethod::Naive) {
      const ReflectanceToRgb to_rgb = ReflectanceToRgb::make(space, TristimulusWeights::for_reflectance(observer, illuminant_by_name("D65"), grid));
      for (std::size_t k = 0; k < bands; ++k)
        material_rgb.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3f(float(to_rgb.r[k]), float(to_rgb.g[k]), float(to_rgb.b[k]));
    } else {  // prefiltered by the first light: RGB(ρ E) / RGB(E)
      material_rgb = (light_rgb[0].cwiseInverse().asDiagonal() * space.from_xyz).cast<float>() * spectral[0];
    }
  }
  std::vector<Eigen::Matrix3f> rgb_to_xyz;  // to_xyz · diag(light RGB), per SPD
  for (const auto& l : light_rgb) rgb_to_xyz.push_back((space.to_xyz * l.asDiagonal()).cast<float>());
  parallel_for(
      texels,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t t = begin; t < end; ++t)
          for (std::size_t j = 0; j < nb; ++j) {
            const auto values = rep.basis(t % rep.width(), t / rep.width(), j);
            const Eigen::Map<const Eigen::VectorXf> b(values.data(), static_cast<Eigen::Index>(bands));
            if (options.mode == RenderMode::Rgb) {
              const Eigen::Vector3f rgb = material_rgb * b;
              for (std::size_t sp = 0; sp < spds.size(); ++sp) triples[(sp * texels + t) * nb + j] = rgb_to_xyz[sp] * rgb;
            } else {
              for (std::size_t sp = 0; sp < spds.size(); ++sp) triples[(sp * texels + t) * nb + j] = spectral[sp] * b;
            }
          }
      },
      options.threads ? options.threads : default_thread_count());
  return triples;
}

namespace {

// Texel (0, 0) of a representation as a whole one-texel representation.
class FirstTexel final : public Representation {
public:
  explicit FirstTexel(const Representation& r) : r_(r) {}
  std::string type() const override { return r_.type(); }
  const WavelengthGrid& grid() const override { return r_.grid(); }
  std::size_t width() const override { return 1; }
  std::size_t height() const override { return 1; }
  std::size_t basis_count() const override { return r_.basis_count(); }
  std::span<const float> basis(std::size_t, std::size_t, std::size_t j) const override { return r_.basis(0, 0, j); }
  void weights(std::size_t, std::size_t, const Vec3& wi, const Vec3& wo, std::span<double> c) const override { r_.weights(0, 0, wi, wo, c); }

private:
  const Representation& r_;
};

}  // namespace

std::vector<Eigen::Vector3f> shared_basis_triples(const Representation& rep, const std::vector<SampledSpectrum>& spds, const RenderOptions& options) {
  return texel_triples(FirstTexel(rep), spds, options);
}

Eigen::Vector3d light_white(const SampledSpectrum& spd, const WavelengthGrid& grid, const Observer& observer) {
  return spd_weights(spd, grid, observer).white;
}

RenderResult render(const AppearanceSurface& surface, const Camera& camera, const std::vector<Light>& lights, const RenderOptions& options) {
  validate_scene(camera, lights, surface);
  const Representation& rep = surface.representation();
  const Observer& observer = options.observer ? *options.observer : Observer::cie1931();
  const WavelengthGrid& grid = rep.grid();
  const std::size_t bands = grid.count, nb = rep.basis_count(), texels = rep.width() * rep.height();

  // Distinct SPDs, and which one each light uses.
  std::vector<SpdWeights> spds;
  std::vector<SampledSpectrum> distinct;
  std::vector<std::size_t> light_spd;
  for (const Light& l : lights) {
    SpdWeights w = spd_weights(l.spd, grid, observer);
    std::size_t s = 0;
    while (s < spds.size() && spds[s].spd != w.spd) ++s;
    if (s == spds.size()) spds.push_back(std::move(w)), distinct.push_back(l.spd);
    light_spd.push_back(s);
  }

  // Per (SPD, texel, basis) XYZ triples (not for brute force, which integrates every band).
  const std::vector<Eigen::Vector3f> triples = options.mode == RenderMode::SpectralBruteForce ? std::vector<Eigen::Vector3f>{} : texel_triples(rep, distinct, options);

  RenderResult result;
  result.width = camera.width, result.height = camera.height;
  result.xyz.assign(camera.width * camera.height, Eigen::Vector3f::Zero());
  result.texel.assign(camera.width * camera.height, -1);
  result.white.setZero();
  // The reference white: a flat diffuser at the centre of the heightfield's base, or for an
  // object one at its centre facing each light.
  const TriangleMesh::Box box = surface.bounds();
  const Vec3 centre = surface.closed() ? Vec3(0.5 * (box.low + box.high)) : Vec3(0.5 * (box.low.x() + box.high.x()), 0.5 * (box.low.y() + box.high.y()), 0.0);
  for (std::size_t l = 0; l < lights.size(); ++l) {
    const LightSample ls = sample_light(lights[l], centre);
    result.white += ls.irradiance * (surface.closed() ? 1.0 : std::max(0.0, ls.direction.z())) * spds[light_spd[l]].white;
  }

  std::vector<Eigen::Vector3d> cmf_step(bands);  // x̄, ȳ, z̄ × Δλ on the material grid
  for (std::size_t k = 0; k < bands; ++k)
    cmf_step[k] = grid.step * Eigen::Vector3d(observer.xbar.at(grid[k], Extrapolation::Zero),
                                              observer.ybar.at(grid[k], Extrapolation::Zero),
                                              observer.zbar.at(grid[k], Extrapolation::Zero));
  const CameraRays rays(camera, box);
  const unsigned spp = std::max(options.samples_per_pixel, 1u);
  result.coverage.assign(camera.width * camera.height, 0.f);
  result.mixed.assign(camera.width * camera.height, 0);
  const std::vector<std::uint16_t>& regions = surface.regions();
  std::atomic<std::size_t> rows_done{0};
  const double epsilon = surface.epsilon();
  parallel_for(
      camera.height,
      [&](std::size_t row_begin, std::size_t row_end) {
        std::vector<double> c(nb), spectrum(bands);
        // XYZ of the point the ray hits, under every light; its nearest texel, or −1 for a miss.
        // `region`: the region every filtered texel so far lies in (−1 before the first, −2 mixed).
        const auto shade = [&](const Ray& ray, Eigen::Vector3d& xyz, int& region) -> std::int32_t {
          const auto hit = surface.intersect(ray, options.filter);
          if (!hit) return -1;
          const TexelFootprint& footprint = hit->footprint;
          if (!regions.empty())
            for (int f = 0; f < footprint.count; ++f) {
              const int r = regions[footprint.texel[f]];
              region = region == -1 || region == r ? r : -2;
            }
          const Vec3& n = hit->normal;
          const Vec3 view = -ray.direction.normalized();
          if (options.mode == RenderMode::SpectralBruteForce) std::fill(spectrum.begin(), spectrum.end(), 0.0);
          for (std::size_t l = 0; l < lights.size(); ++l) {
            const LightSample ls = sample_light(lights[l], hit->position);
            const double cos_i = ls.direction.dot(n);
            if (cos_i <= 0) continue;
            if (options.shadows && surface.occluded({hit->position + epsilon * hit->offset_normal, ls.direction}, ls.distance)) continue;
            for (int f = 0; f < footprint.count; ++f) {
              const std::size_t t = footprint.texel[f], tx = t % rep.width(), ty = t / rep.width();
              rep.weights(tx, ty, hit->frames[f].to_local(ls.direction), hit->frames[f].to_local(view), c);
              // π: a white diffuser at normal incidence has Y = intensity
              const double g = M_PI * ls.irradiance * cos_i * footprint.weight[f];
              if (options.mode == RenderMode::SpectralBruteForce) {
                const std::vector<double>& s = spds[light_spd[l]].spd;
                for (std::size_t j = 0; j < nb; ++j) {
                  const auto b = rep.basis(tx, ty, j);
                  for (std::size_t k = 0; k < bands; ++k) spectrum[k] += g * c[j] * b[k] * s[k];
                }
              } else {
                const Eigen::Vector3f* tr = &triples[(light_spd[l] * texels + t) * nb];
                for (std::size_t j = 0; j < nb; ++j) xyz += (g * c[j]) * tr[j].cast<double>();
              }
            }
          }
          if (options.mode == RenderMode::SpectralBruteForce)
            for (std::size_t k = 0; k < bands; ++k) xyz += spectrum[k] * cmf_step[k];
          return hit->texel;
        };
        for (std::size_t py = row_begin; py < row_end; ++py) {
          for (std::size_t px = 0; px < camera.width; ++px) {
            Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
            std::int32_t texel = -1;
            unsigned hits = 0;
            int region = -1;
            for (unsigned s = 0; s < spp; ++s) {
              const auto [dx, dy] = pixel_sample(px, py, s, spp);
              const std::int32_t t = shade(rays.ray_at(static_cast<double>(px) + dx, static_cast<double>(py) + dy), xyz, region);
              if (t < 0) continue;
              if (hits++ == 0) texel = t;
            }
            const std::size_t p = py * camera.width + px;
            result.xyz[p] = (xyz / spp).cast<float>();
            result.texel[p] = texel;
            result.coverage[p] = static_cast<float>(hits) / static_cast<float>(spp);
            result.mixed[p] = region == -2;
          }
          const std::size_t done = ++rows_done;
          // The first worker reports for all, so the callback never runs twice at once.
          if (options.progress && row_begin == 0 && (done % 16 == 0 || done == camera.height))
            options.progress(static_cast<double>(done) / static_cast<double>(camera.height));
        }
      },
      options.threads ? options.threads : default_thread_count());
  return result;
}

RenderResult render(const Material& material, const Camera& camera, const std::vector<Light>& lights, const RenderOptions& options) {
  return render(HeightfieldSurface(material), camera, lights, options);
}

RenderResult render(const Object& object, const Camera& camera, const std::vector<Light>& lights, const RenderOptions& options) {
  return render(ObjectSurface(object), camera, lights, options);
}

}  // namespace spax
