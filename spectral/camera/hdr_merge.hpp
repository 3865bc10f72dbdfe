// HDR merge of exposure brackets from a linear sensor: black-level (or dark-frame) subtraction,
// saturation and ADC-floor masks, and the inverse-variance weights of Granados et al. 2010.
#pragma once
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "spectral/camera/sensor.hpp"

namespace spax {

// Per-pixel flags of a merged frame.
enum HdrFlag : std::uint8_t {
  kHdrSaturated = 1,  // every exposure saturated: the value is a lower bound, the variance infinite
  kHdrDark = 2,       // every exposure at the ADC floor: the value is 0, the variance infinite
  kHdrDropped = 4,    // some exposures were dropped (saturated or at the floor); the rest were merged
};

struct LinearBracket {
  std::span<const std::uint16_t> dn;  // the frame, row-major
  double exposure_s = 0;
  // Optional per-pixel dark level in DN (a master dark frame at this exposure); when empty,
  // dark_level_dn if it is a number (a dark frame's mean), else the sensor's black level plus
  // dark current × exposure, is subtracted.
  std::span<const float> dark_dn = {};
  double dark_level_dn = std::numeric_limits<double>::quiet_NaN();
};

// Photo-electrons per second per pixel, their variance, and HdrFlag bits.
struct HdrImage {
  std::vector<float> value, variance;
  std::vector<std::uint8_t> flags;
};

inline constexpr std::size_t kMaxBrackets = 16;

// The DN at and above which a reading is treated as clipped (full well or ADC maximum, less a
// margin of four read-noise σ so clipped readings with noise on top are still caught).
double saturation_dn(const SensorModel& sensor);

// Brackets in increasing exposure; all the same size. Each pixel: e_i = (DN_i − dark_i)·gain;
// a reading is dropped when clipped, at the ADC floor (0), or when a shorter exposure clipped.
// The first estimate X₀ = Σe/Σt (Poisson ML) fixes the variances v_i = (X₀ + dark)t_i + σr² +
// g²/12, then X = Σ(t_i e_i/v_i) / Σ(t_i²/v_i) with variance 1/Σ(t_i²/v_i). Where a clipped
// exposure's expected electrons lie within 4σ of its clip, the kept readings alone would be
// biased low, so X is refined by the censored (Tobit) likelihood; a bias of ≤ 0.25 % (¼ σ)
// remains there (tests/hdr_merge_test.cpp). Unbiased elsewhere: X may be negative in the dark.
// Throws InputError (naming the bracket) for sizes that differ or times that do not increase.
void merge_linear(std::span<const LinearBracket> brackets, const SensorModel& sensor, float* value, float* variance,
                  std::uint8_t* flags);
HdrImage merge_linear(std::span<const LinearBracket> brackets, const SensorModel& sensor);

// The straightforward baseline for the benchmark: the same estimator written per pixel with
// doubles and no blocking.
void merge_linear_reference(std::span<const LinearBracket> brackets, const SensorModel& sensor, float* value, float* variance,
                            std::uint8_t* flags);

// Checks a bracket set; `names` (optional, one per bracket) name the frames in messages.
void check_brackets(std::span<const LinearBracket> brackets, const std::vector<std::string>& names = {});

}  // namespace spax
