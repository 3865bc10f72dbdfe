#include "fit/frames/capture_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "render/device/capture_geometry.hpp"
#include "spectral/error.hpp"
#include "spectral/camera/hdr_merge.hpp"
#include "spectral/camera/photon_transfer.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

std::string frame_label(const Capture& c, std::size_t index) {
  const CaptureFrame& f = c.frames[index];
  return f.file + "#" + std::to_string(f.subimage);
}

// Σ SPD × filter × QE at 1 nm, and the same weighted by a reflectance: what a band measures.
struct Band {
  std::vector<double> weight;  // 380..780 nm at 1 nm
  double total = 0;
  double of(const SampledSpectrum& reflectance) const {
    double sum = 0;
    for (std::size_t k = 0; k < weight.size(); ++k) sum += weight[k] * reflectance.at(380.0 + static_cast<double>(k), Extrapolation::Clamp);
    return sum / total;
  }
};

Band band_of(const CaptureLight& light, const CaptureFilter* filter, const CaptureCamera& camera) {
  Band b;
  for (int nm = 380; nm <= 780; ++nm) {
    const double w = light.spd.at(nm, Extrapolation::Zero) * camera.qe.at(nm, Extrapolation::Zero) *
                     (filter ? filter->transmission.at(nm, Extrapolation::Zero) : 1.0);
    b.weight.push_back(w), b.total += w;
  }
  if (!(b.total > 0)) throw InputError("capture: light " + light.id + (filter ? " behind filter " + filter->id : "") + " gives camera " + camera.id + " no signal");
  return b;
}

// Per view (camera, turntable step): where each pixel meets the holder plane, and which
// standard it sees whole (the pixel's footprint inside the square), −1 for none.
struct ViewGeometry {
  std::vector<Eigen::Vector3d> point;  // turned frame, centred; NaN when the ray misses the plane
  std::vector<float> falloff;
  std::vector<int> standard;
};

ViewGeometry view_geometry(const Capture& c, const CaptureCamera& cam, const StepFrame& step) {
  ViewGeometry g;
  const std::size_t n = std::size_t(cam.width) * cam.height;
  g.point.assign(n, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  g.falloff.resize(n), g.standard.assign(n, -1);
  auto plane_point = [&](double x, double y, Eigen::Vector3d& q) { return hit_holder_plane(camera_ray(cam, x, y, step), q); };
  for (std::uint32_t py = 0; py < cam.height; ++py)
    for (std::uint32_t px = 0; px < cam.width; ++px) {
      const std::size_t i = std::size_t(py) * cam.width + px;
      const PixelRay ray = camera_ray(cam, px + 0.5, py + 0.5, step);
      g.falloff[i] = static_cast<float>(ray.falloff);
      Eigen::Vector3d q, qx, qy;
      if (!hit_holder_plane(ray, q) || !plane_point(px + 1.5, py + 0.5, qx) || !plane_point(px + 0.5, py + 1.5, qy)) continue;
      g.point[i] = q;
      const double footprint = std::max((qx - q).norm(), (qy - q).norm());  // mm per pixel here
      for (std::size_t s = 0; s < c.standards.size(); ++s) {
        const CaptureStandard& st = c.standards[s];
        const double inside = 0.5 * (st.size_mm - footprint);  // the whole pixel on the standard
        if (std::abs(q.x() - st.x_mm) <= inside && std::abs(q.y() - st.y_mm) <= inside) g.standard[i] = static_cast<int>(s);
      }
    }
  return g;
}

// Mean after dropping values more than 4 robust σ (1.4826 MAD) from the median.
double trimmed_mean(std::vector<double> v, std::size_t& kept) {
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (double& x : sorted) x = std::abs(x - median);
  std::sort(sorted.begin(), sorted.end());
  const double spread = 4 * 1.4826 * sorted[sorted.size() / 2];
  double sum = 0;
  kept = 0;
  for (double x : v)
    if (std::abs(x - median) <= spread) sum += x, ++kept;
  return kept ? sum / static_cast<double>(kept) : median;
}

}  // namespace

std::string calibrated_frame_name(const CalibratedFrame& f) {
  std::string name = f.camera + "_step" + std::to_string(f.step);
  if (f.pattern >= 0) return name + "_p" + std::to_string(f.pattern);
  name += "_" + f.light;
  if (!f.filter.empty()) name += "_" + f.filter;
  return name;
}

namespace {
// Frees a frame's pixels (assigning {} would keep the vectors' capacity).
void release_pixels(CalibratedFrame& f) {
  std::vector<float>().swap(f.value), std::vector<float>().swap(f.variance), std::vector<std::uint8_t>().swap(f.flags);
}
}  // namespace

FramePixels frame_pixels(const CalibratedFrame& f, FramePixelBuffer& buffer) {
  if (!f.spill) return {f.value.data(), f.variance.data(), f.flags.data()};
  f.spill->read(f.spill_at, std::size_t(f.width) * f.height, f.spill_scale, buffer.value, buffer.variance, buffer.flags);
  return {buffer.value.data(), buffer.variance.data(), buffer.flags.data()};
}

CaptureCalibration calibrate_capture(const Capture& c, const FrameReader& read, const std::function<void(double)>& progress, const CalibrationOptions& options) {
  // A lit frame's pixels to the spill once its standards are read (the scale is applied later).
  auto spill = [&](CalibratedFrame& cf) {
    if (!options.spill) return;
    cf.spill_at = options.spill->write(cf.value, cf.variance, cf.flags), cf.spill = options.spill;
    release_pixels(cf);
  };
  CaptureCalibration out;
  // Dark levels per camera and exposure time: the mean of every dark frame's pixels.
  std::map<std::pair<std::string, double>, std::pair<double, std::size_t>> dark;  // sum of means, count
  for (std::size_t i = 0; i < c.frames.size(); ++i) {
    if (!c.frames[i].dark) continue;
    const std::vector<std::uint16_t> dn = read(i);
    double sum = 0;
    for (std::uint16_t v : dn) sum += v;
    auto& slot = dark[{c.frames[i].camera, c.frames[i].exposure_s}];
    slot.first += sum / static_cast<double>(std::max<std::size_t>(dn.size(), 1)), slot.second += 1;
  }
  for (const auto& [key, value] : dark) {
    const CaptureCamera& cam = capture_item(c.cameras, key.first, "camera");
    const double model = cam.sensor.black_level + (cam.sensor.noise_known() ? cam.sensor.dark_current * key.second / cam.sensor.gain : 0.0);
    out.dark_levels.push_back({key.first, key.second, value.first / static_cast<double>(value.second), model, value.second});
  }

  // Brackets: frames of one camera, step, light, filter, pattern and projector position, in order
  // of first appearance.
  std::map<std::tuple<std::string, std::uint32_t, std::string, std::string, int, std::uint32_t>, std::size_t> group_of;
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < c.frames.size(); ++i) {
    const CaptureFrame& f = c.frames[i];
    if (f.dark) continue;
    const auto key = std::make_tuple(f.camera, f.step, f.light, f.filter, f.pattern, f.projector_position);
    auto [it, fresh] = group_of.try_emplace(key, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(i);
  }
  for (auto& g : groups) {
    std::stable_sort(g.begin(), g.end(), [&](std::size_t a, std::size_t b) { return c.frames[a].exposure_s < c.frames[b].exposure_s; });
    for (std::size_t k = 1; k < g.size(); ++k)
      if (c.frames[g[k]].exposure_s == c.frames[g[k - 1]].exposure_s)
        throw InputError("capture: frames " + frame_label(c, g[k - 1]) + " and " + frame_label(c, g[k]) + " bracket the same light at the same exposure (" +
                         format_number(c.frames[g[k]].exposure_s) + " s)");
  }

  // Sensors whose manifest leaves out gain and read noise: photon transfer from the dark frames
  // and the bracket pairs of that camera (up to ~4 million pixels of them).
  std::map<std::string, SensorModel> sensors;
  for (const CaptureCamera& cam : c.cameras) {
    SensorModel sensor = cam.sensor;
    if (!sensor.noise_known()) {
      std::vector<std::vector<std::uint16_t>> dark_frames, bracket_frames;
      for (std::size_t i = 0; i < c.frames.size(); ++i)
        if (c.frames[i].dark && c.frames[i].camera == cam.id) dark_frames.push_back(read(i));
      struct PairIndex { std::size_t a, b; };
      std::vector<PairIndex> pair_index;
      for (const auto& g : groups) {
        if (c.frames[g.front()].camera != cam.id || g.size() < 2 || c.frames[g.front()].pattern >= 0) continue;
        for (std::size_t k = 0; k + 1 < g.size(); ++k) {
          bracket_frames.push_back(read(g[k])), bracket_frames.push_back(read(g[k + 1]));
          pair_index.push_back({g[k], g[k + 1]});
        }
        if (pair_index.size() * std::size_t(cam.width) * cam.height >= 4000000) break;  // plenty; bounds the memory
      }
      auto dark_level = [&](double t) {
        auto it = dark.find({cam.id, t});
        return it != dark.end() ? it->second.first / static_cast<double>(it->second.second) : sensor.black_level;
      };
      // The full well in DN is unknown too: stay 10 % below the largest reading seen, which a
      // bright part of any bracketed scene pushes to the clip.
      std::uint16_t brightest = 0;
      for (const auto& f : bracket_frames)
        for (std::uint16_t v : f) brightest = std::max(brightest, v);
      const double clip = sensor.black_level + 0.9 * (brightest - sensor.black_level);
      std::vector<DarkSample> darks;
      for (const auto& d : dark_frames) darks.push_back({d});
      std::vector<BracketPair> pairs;
      for (std::size_t k = 0; k < pair_index.size(); ++k) {
        const double ts = c.frames[pair_index[k].a].exposure_s, tl = c.frames[pair_index[k].b].exposure_s;
        pairs.push_back({bracket_frames[2 * k], bracket_frames[2 * k + 1], tl / ts, dark_level(ts), dark_level(tl), clip});
      }
      try {
        const NoiseEstimate e = estimate_sensor_noise(darks, pairs);
        sensor.gain = e.gain, sensor.read_noise = e.read_noise;
        // The clip in DN is full well / gain, and a gain off by 0.3 % moves it past the clipped
        // readings. Take the clip from the data instead: 8σ below the brightest reading seen
        // (clipped readings scatter ±4σ about it). Without any clipped pixel this drops only the
        // top few DN of the brightest ones.
        const double sigma_dn = std::sqrt(e.read_noise * e.read_noise / (e.gain * e.gain) + 1.0 / 12.0);
        sensor.full_well = std::max(1.0, (brightest - sensor.black_level - 4 * sigma_dn) * e.gain);
        out.noise_estimates.push_back({cam.id, e.gain, e.read_noise, e.pixels});
      } catch (const InputError& e) {
        throw InputError("camera " + cam.id + ": " + e.what());
      }
    }
    sensors.emplace(cam.id, sensor);
  }

  std::map<std::pair<std::string, std::uint32_t>, ViewGeometry> views;
  for (const auto& g : groups) {
    const CaptureFrame& f = c.frames[g.front()];
    if (!views.count({f.camera, f.step}))
      views.emplace(std::make_pair(f.camera, f.step), view_geometry(c, capture_item(c.cameras, f.camera, "camera"), step_frame(c, f.step)));
  }

  out.frames.resize(groups.size());
  std::vector<double> band_total(groups.size(), 0.0);
  std::vector<std::pair<std::size_t, std::string>> unscaled;  // frames with no standard in view, and the error if nothing helps
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const std::vector<std::size_t>& g = groups[gi];
    const CaptureFrame& first = c.frames[g.front()];
    const CaptureCamera& cam = capture_item(c.cameras, first.camera, "camera");
    CalibratedFrame& cf = out.frames[gi];
    cf.camera = first.camera, cf.light = first.light, cf.filter = first.filter, cf.step = first.step, cf.pattern = first.pattern;
    cf.sources = g, cf.width = cam.width, cf.height = cam.height;
    std::vector<std::vector<std::uint16_t>> dn;
    std::vector<LinearBracket> brackets;
    std::vector<std::string> names;
    for (std::size_t i : g) dn.push_back(read(i)), names.push_back(frame_label(c, i));
    for (std::size_t k = 0; k < g.size(); ++k) {
      LinearBracket b{dn[k], c.frames[g[k]].exposure_s};
      if (auto it = dark.find({cam.id, b.exposure_s}); it != dark.end()) b.dark_level_dn = it->second.first / static_cast<double>(it->second.second);
      brackets.push_back(b);
    }
    check_brackets(brackets, names);
    const std::size_t n = dn.front().size();
    cf.value.resize(n), cf.variance.resize(n), cf.flags.resize(n);
    merge_linear(brackets, sensors.at(cam.id), cf.value.data(), cf.variance.data(), cf.flags.data());
    if (std::all_of(cf.flags.begin(), cf.flags.end(), [](std::uint8_t f) { return f == kHdrSaturated; }))
      throw InputError("capture: every pixel of " + names.front() + (names.size() > 1 ? " … " + names.back() : "") + " is clipped in every exposure");
    const ViewGeometry& view = views.at({first.camera, first.step});
    for (std::size_t p = 0; p < n; ++p) {  // flat field: the camera's fall-off
      cf.value[p] /= view.falloff[p];
      cf.variance[p] /= view.falloff[p] * view.falloff[p];
    }
    if (first.pattern >= 0) {
      if (!options.pattern_pixels) release_pixels(cf);
      continue;
    }

    // Scale from the standards: each standard's pixels give value / geometry; a trimmed mean
    // per standard, then K by weighted least squares of those means against the band reflectances.
    const CaptureLight& light = capture_item(c.lights, first.light, "light");
    const CaptureFilter* filter = first.filter.empty() ? nullptr : &capture_item(c.filters, first.filter, "filter");
    const Band band = band_of(light, filter, cam);
    const Eigen::Vector3d source = step_frame(c, first.step).point(light.position);
    std::vector<std::vector<double>> ratios(c.standards.size());
    for (std::size_t p = 0; p < n; ++p) {
      if (view.standard[p] < 0 || cf.flags[p] & (kHdrSaturated | kHdrDark)) continue;
      const Eigen::Vector3d to_light = source - view.point[p];
      const double d = to_light.norm(), cos_i = to_light.z() / d;
      if (cos_i <= 0) continue;
      const double geometry = cos_i * (kReferenceDistanceMm / d) * (kReferenceDistanceMm / d);
      ratios[static_cast<std::size_t>(view.standard[p])].push_back(cf.value[p] / geometry);
    }
    std::vector<double> mean(c.standards.size()), weight(c.standards.size()), reference(c.standards.size());
    for (std::size_t s = 0; s < c.standards.size(); ++s) {
      reference[s] = band.of(c.standards[s].reflectance);
      if (ratios[s].empty()) continue;
      std::size_t kept = 0;
      mean[s] = trimmed_mean(ratios[s], kept);
      weight[s] = static_cast<double>(kept);
    }
    auto fit_scale = [&](std::size_t skip) {
      double num = 0, den = 0;
      // Shot noise: var(mean_s) ∝ K·ρ_s / n_s, so the weighted fit of mean_s = K ρ_s is Σ n m / Σ n ρ.
      for (std::size_t s = 0; s < c.standards.size(); ++s)
        if (s != skip && weight[s] > 0) num += weight[s] * mean[s], den += weight[s] * reference[s];
      return den > 0 ? num / den : std::numeric_limits<double>::quiet_NaN();
    };
    band_total[gi] = band.total;
    cf.scale = fit_scale(c.standards.size());
    if (!(cf.scale > 0) && cam.white_e_per_s > 0) {  // no standard in view: the device's own radiometric calibration
      const CaptureLight* reference = nullptr;
      for (const CaptureLight& l : c.lights)
        if (!reference && l.kind == "white") reference = &l;
      if (!reference) throw InputError("capture: camera " + cam.id + " has white_e_per_s, which is relative to a white light, but the capture has none");
      cf.scale = cam.white_e_per_s * band.total / band_of(*reference, nullptr, cam).total * light.intensity;
      cf.scale_from = "manifest";
      cf.calibrated = true;
      spill(cf);
      if (progress) progress(static_cast<double>(gi + 1) / static_cast<double>(groups.size()));
      continue;
    }
    if (!(cf.scale > 0)) {
      unscaled.push_back({gi, "capture: " + names.front() + " (camera " + cam.id + ", light " + light.id + (filter ? ", filter " + filter->id : "") +
                                  "): no reflectance standard in view, and no other camera saw one under this light, so the frame cannot be calibrated"});
      spill(cf);
      continue;
    }
    for (std::size_t s = 0; s < c.standards.size(); ++s) {
      if (weight[s] <= 0) continue;
      const double others = fit_scale(s);
      cf.standards.push_back({c.standards[s].id, static_cast<std::size_t>(weight[s]), reference[s], mean[s] / (others > 0 ? others : cf.scale)});
    }
    cf.band_correction = cf.scale / (band.total * light.intensity);  // normalised below, against the white LEDs
    cf.calibrated = true;
    spill(cf);
    if (progress) progress(static_cast<double>(gi + 1) / static_cast<double>(groups.size()));
  }
  // A camera that sees no standard whole (a steep one at low resolution) borrows the scale of the
  // camera that saw most of them under the same light, filter and step, times the ratio of their
  // predicted band responses (SPD × filter × QE): this assumes the cameras' optics pass the same
  // light, as the manifest has no per-camera aperture.
  for (const auto& [gi, message] : unscaled) {
    CalibratedFrame& cf = out.frames[gi];
    std::size_t donor = out.frames.size(), best = 0;
    for (std::size_t k = 0; k < out.frames.size(); ++k) {
      const CalibratedFrame& o = out.frames[k];
      if (!o.calibrated || !o.scale_from.empty() || o.step != cf.step || o.light != cf.light || o.filter != cf.filter) continue;
      std::size_t pixels = 0;
      for (const StandardReading& r : o.standards) pixels += r.pixels;
      if (pixels > best) best = pixels, donor = k;
    }
    if (donor == out.frames.size()) throw InputError(message);
    cf.scale = out.frames[donor].scale * band_total[gi] / band_total[donor];
    cf.scale_from = out.frames[donor].camera;
    cf.calibrated = true;
  }
  for (CalibratedFrame& cf : out.frames) {
    if (!cf.calibrated) continue;
    const float inverse = static_cast<float>(1.0 / cf.scale);
    if (cf.spill) cf.spill_scale = inverse;  // FrameSpill::read multiplies the same way
    for (std::size_t p = 0; p < cf.value.size(); ++p) cf.value[p] *= inverse, cf.variance[p] *= inverse * inverse;
  }

  // Band corrections relative to the median white LED of the same view: 1 when the device's
  // SPD × filter × QE predicts the standards' reading, otherwise the factor to correct it by.
  std::map<std::pair<std::string, std::uint32_t>, std::vector<double>> white;
  for (const CalibratedFrame& f : out.frames)
    if (f.calibrated && f.scale_from.empty() && f.filter.empty() && capture_item(c.lights, f.light, "light").kind == "white")
      white[{f.camera, f.step}].push_back(f.band_correction);
  for (CalibratedFrame& f : out.frames) {
    if (!f.calibrated || !f.scale_from.empty()) {
      f.band_correction = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    auto it = white.find({f.camera, f.step});
    if (it == white.end()) {
      f.band_correction = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    std::vector<double> v = it->second;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    f.band_correction /= v[v.size() / 2];
  }
  for (const CaptureStandard& st : c.standards) {
    CaptureCalibration::StandardSummary summary{st.id, 0, 0};
    double weights = 0;
    for (const CalibratedFrame& f : out.frames)
      for (const StandardReading& r : f.standards)
        if (r.id == st.id) {
          const double w = f.scale * r.reference * static_cast<double>(r.pixels);
          summary.relative_error += w * (r.measured / r.reference - 1), weights += w, ++summary.frames;
        }
    if (weights > 0) summary.relative_error /= weights;
    out.standards.push_back(summary);
  }
  return out;
}

}  // namespace spax
