// Non-linear cameras (RGB photographs): response recovery from brackets (Debevec & Malik 1997,
// monotone and weighted in grey levels), and the merge of brackets through a response.
// Robertson et al. 2003's alternation was removed: it has no smoothness term, so with brackets of
// one constant exposure ratio it cannot choose among the curves that fit them equally well, and
// it drifted (worst relative error 0.43 on a gamma camera in tests/camera_response_test.cpp).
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

// g(z) = ln of the exposure (irradiance × time) that produces value z, for z = 0..levels−1
// (Debevec & Malik's g; exp(g) is the inverse response).
struct CameraResponse {
  std::vector<double> g;
  std::size_t levels() const { return g.size(); }
};

// The linear response z = levels−1 at exposure 1: g(z) = ln(z / (levels−1)); g(0) is given
// the value half a level would have, so the curve stays finite.
CameraResponse linear_response(std::size_t levels);

struct ResponseOptions {
  // Debevec & Malik's λ, relative to the data's mean weight per level (so it does not depend on
  // the number of pixels). The paper leaves λ to the user; OpenCV's default is 10 on 70 pixels.
  // 30 recovers known curves within 1.2 % in the tests (10: 2 %); on the real brackets of
  // bench/hdr_reprediction.py the re-prediction error moves by under 1 % between 10 and 100.
  double smoothness = 30;
  std::size_t samples = 0;  // pixels used; 0: every pixel at a fixed stride, at most 65536
};

// Values within 1 % of 0 or of the maximum are never used, by the recovery or the merge: they
// are clipped (or crushed) as often as not.
std::size_t clip_margin(std::size_t levels);

// Debevec & Malik 1997: least squares in g over rows w(z)·(g(z) − ln E_i − ln t) with λ·w(z)·g''
// smoothness and g(mid) = 0, w the hat of the paper. The pixels' ln E_i are eliminated exactly
// (a Schur complement per pixel), so the system has one unknown per level and every pixel can
// take part: pixels at a fixed stride over the whole image, edges and texture included, with at
// least two usable values. g is strictly increasing by constraint (g(z+1) − g(z) ≥ 1e-4, an
// active-set non-negative least squares on the increments), not clamped after the solve. Data
// of more than 256 levels is binned to 256 for the solve and g interpolated back to every level.
CameraResponse recover_response_debevec(std::span<const ResponseBracket> brackets, std::size_t levels,
                                        const ResponseOptions& options = {});

// The merged exposure E per pixel (in g's units per unit time): the maximum-likelihood E under
// noise constant in grey levels, i.e. the E whose predicted values f(ln E + ln t) = g⁻¹(…) are
// nearest the observed ones in least squares over the usable values. Started from the log
// average weighted by 1/g'(z)², then Gauss–Newton steps through g⁻¹. A pixel with no usable
// value gets the shortest exposure's exp(g(max))/t if it is clipped there (a lower bound) or the
// longest's exp(g(0))/t, and is counted in `unusable`. Brackets in any order.
struct ResponseMerge {
  std::vector<float> irradiance;
  std::size_t unusable = 0;
};
ResponseMerge merge_with_response(std::span<const ResponseBracket> brackets, const CameraResponse& response);

}  // namespace spax
