// Non-linear cameras (RGB photographs): response recovery from brackets by Debevec & Malik 1997
// and by Robertson et al. 2003, and the weighted merge of brackets through a response.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace spax {

// One channel of one bracket: pixel values 0..levels−1, row-major.
struct ResponseBracket {
  std::span<const std::uint16_t> values;
  double exposure_s = 0;
};

// g(z) = ln of the exposure (irradiance × time) that produces value z, for z = 0..levels−1.
// Debevec & Malik's g; exp(g) is Robertson's inverse response I.
struct CameraResponse {
  std::vector<double> g;
  std::size_t levels() const { return g.size(); }
};

// The linear response z = levels−1 at exposure 1: g(z) = ln(z / (levels−1)); g(0) is given
// the value half a level would have, so the curve stays finite.
CameraResponse linear_response(std::size_t levels);

struct ResponseOptions {
  double smoothness = 20;      // Debevec & Malik's λ (for 8-bit data; scaled by levels/256)
  std::size_t samples = 0;     // pixels used; 0: enough for the system to be well determined
  int robertson_iterations = 30;
};

// Solves Debevec & Malik's least-squares system (hat weights, λ·g'' smoothness, g(mid) = 0) on
// pixels chosen to span the value range of the middle exposure. Data of more than 1024 levels
// is binned to 1024 for the solve and g interpolated back to every level.
CameraResponse recover_response_debevec(std::span<const ResponseBracket> brackets, std::size_t levels,
                                        const ResponseOptions& options = {});

// Robertson, Borman & Stevenson 2003: alternate the irradiances and the inverse response I
// (Gaussian-like weights), I(mid) = 1, from a linear start; monotonicity enforced at the end.
// Without a smoothness term it cannot choose among the curves that brackets with one constant
// exposure ratio fit equally well, and with noise it drifts among them: prefer Debevec there
// (tests/camera_response_test.cpp measures both).
CameraResponse recover_response_robertson(std::span<const ResponseBracket> brackets, std::size_t levels,
                                          const ResponseOptions& options = {});

// Merged irradiance x = Σ w(z) t I(z) / Σ w(z) t² with hat weights (zero within 2 % of 0 and of
// the maximum, so clipped values never count). A pixel with no usable value gets the shortest
// exposure's I(max)/t if it is clipped there (a lower bound) or the longest's I(min)/t, and is
// reported in `unusable`.
struct ResponseMerge {
  std::vector<float> irradiance;
  std::size_t unusable = 0;
};
ResponseMerge merge_with_response(std::span<const ResponseBracket> brackets, const CameraResponse& response);

}  // namespace spax
