// The colour audit: the same scene rendered spectrally (the reference) and by an RGB pipeline
// under each illuminant, compared pixel by pixel in CIEDE2000, overall and per region; for a flat
// material or a whole object alike.
#pragma once
#include <string>
#include <vector>

#include "render/scene/renderer.hpp"

namespace spax {

struct DeltaEStats {
  double mean = 0, median = 0, p95 = 0, max = 0;
  std::size_t pixels = 0;
};

// Mean, median, 95th percentile (nearest rank) and maximum.
DeltaEStats delta_e_stats(std::vector<float> values);

struct RegionAudit {
  std::string name;
  DeltaEStats delta_e;
};

struct IlluminantAudit {
  std::string name;
  SampledSpectrum spd;
  RenderResult spectral, rgb;
  std::vector<float> delta_e;  // per pixel, 0 where there is no material
  std::vector<bool> valid;     // pixels counted in the statistics
  DeltaEStats stats;
  std::vector<RegionAudit> regions;
};

struct AuditOptions {
  const RgbSpace* rgb_space = nullptr;  // srgb when null
  RgbMethod rgb_method = RgbMethod::Naive;
  Camera camera;                          // default: orthographic from above
  double light_theta = M_PI / 4, light_phi = 0;  // the 45°/0° geometry of colour measurement
  TextureFilter filter = TextureFilter::Bilinear;
  unsigned samples_per_pixel = 1;
  std::function<void(double)> progress;            // fraction of all renders done
};

// One audit per illuminant SPD, in the given order. Regions named "none" are left out.
std::vector<IlluminantAudit> audit_surface(const AppearanceSurface& surface, const std::vector<SampledSpectrum>& illuminants,
                                           const AuditOptions& options);
std::vector<IlluminantAudit> audit_material(const Material& material, const std::vector<SampledSpectrum>& illuminants,
                                            const AuditOptions& options);
std::vector<IlluminantAudit> audit_object(const Object& object, const std::vector<SampledSpectrum>& illuminants, const AuditOptions& options);

}  // namespace spax
