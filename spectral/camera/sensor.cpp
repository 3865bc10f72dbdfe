#include "spectral/camera/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "spectral/error.hpp"

namespace spax {

double SensorModel::mean_dn(double electrons, double exposure) const {
  return black_level + (electrons + dark_current * exposure) / gain;
}

double SensorModel::variance_dn(double electrons, double exposure) const {
  return (electrons + dark_current * exposure + read_noise * read_noise) / (gain * gain) + 1.0 / 12.0;
}

std::uint16_t SensorModel::sample(double electrons, double exposure, std::mt19937_64& rng) const {
  const double expected = std::max(0.0, electrons + dark_current * exposure);
  // Poisson for shot noise; its normal limit above 1e6 electrons keeps the draw O(1).
  double collected;
  if (expected < 1e6) {
    std::poisson_distribution<long long> shot(expected);
    collected = static_cast<double>(expected > 0 ? shot(rng) : 0);
  } else {
    std::normal_distribution<double> shot(expected, std::sqrt(expected));
    collected = std::max(0.0, shot(rng));
  }
  collected = std::min(collected, full_well);
  std::normal_distribution<double> read(0.0, read_noise);
  const double dn = black_level + (collected + read(rng)) / gain;
  return static_cast<std::uint16_t>(std::clamp(std::round(dn), 0.0, max_dn()));
}

void SensorModel::validate(const char* what, bool noise_unknown) const {
  auto bad = [&](const char* name, double v, const char* rule) {
    return InputError(std::string(what) + ": " + name + " = " + format_number(v) + " " + rule);
  };
  const bool unknown = noise_unknown && std::isnan(gain) && std::isnan(read_noise);
  if (!unknown && !(gain > 0 && std::isfinite(gain))) throw bad("gain (e-/DN)", gain, "must be positive");
  if (!unknown && !(read_noise >= 0 && std::isfinite(read_noise))) throw bad("read noise (e-)", read_noise, "must be zero or more");
  if (!(dark_current >= 0 && std::isfinite(dark_current))) throw bad("dark current (e-/s)", dark_current, "must be zero or more");
  if (!(adc_bits >= 8 && adc_bits <= 16)) throw bad("ADC bits", adc_bits, "must be 8..16");
  if (!(black_level >= 0 && black_level < max_dn())) throw bad("black level (DN)", black_level, "must lie inside the ADC range");
  if (!(full_well > 0 && std::isfinite(full_well))) throw bad("full well (e-)", full_well, "must be positive");
}

}  // namespace spax
