// The noise model of a linear machine-vision sensor: photo-electrons with shot noise, dark
// current, read noise, gain (e⁻/DN), black level, quantisation and full-well saturation. The
// virtual scanner draws frames from it; the HDR merge weights exposures by its variance.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace spax {

struct SensorModel {
  double gain = 0.5;           // e⁻ per DN
  double read_noise = 2.5;     // e⁻ rms
  double dark_current = 1.0;   // e⁻ per second
  double black_level = 64;     // DN
  double full_well = 10000;    // e⁻
  int adc_bits = 12;

  double max_dn() const { return static_cast<double>((1u << adc_bits) - 1); }

  // Expected DN and its variance (DN²) for a mean of `electrons` photo-electrons in `exposure`
  // seconds, before clipping: mean = black + (e + dark t)/g, var = (e + dark t + σr²)/g² + 1/12.
  double mean_dn(double electrons, double exposure) const;
  double variance_dn(double electrons, double exposure) const;

  // One reading: Poisson(e + dark t) electrons, clipped at full well, plus Gaussian read noise,
  // divided by the gain, offset by the black level, rounded and clipped to the ADC range.
  std::uint16_t sample(double electrons, double exposure, std::mt19937_64& rng) const;

  // Throws InputError naming the parameter when one is not physically meaningful. With
  // `noise_unknown`, a NaN gain and read noise are accepted: a capture whose manifest leaves
  // them out, to be estimated from its data (spectral/camera/photon_transfer.hpp).
  void validate(const char* what, bool noise_unknown = false) const;
  bool noise_known() const { return std::isfinite(gain) && std::isfinite(read_noise); }
};

}  // namespace spax
