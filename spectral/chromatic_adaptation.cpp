#include "spectral/chromatic_adaptation.hpp"

#include <Eigen/LU>
#include <array>
#include <cctype>
#include <utility>

#include "spectral/error.hpp"

namespace spax {
namespace {
const std::array<std::pair<const char*, AdaptationMethod>, 5> kMethods = {{{"xyz-scaling", AdaptationMethod::XyzScaling},
                                                                         {"von-kries", AdaptationMethod::VonKries},
                                                                         {"bradford", AdaptationMethod::Bradford},
                                                                         {"cat02", AdaptationMethod::Cat02},
                                                                         {"cat16", AdaptationMethod::Cat16}}};
}

AdaptationMethod adaptation_method_by_name(std::string_view requested) {
  std::string name(requested);
  for (char& c : name) c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& [n, m] : kMethods)
    if (name == n) return m;
  throw InputError("unknown chromatic adaptation '" + std::string(requested) +
                   "' (known: xyz-scaling, von-kries, bradford, cat02, cat16)");
}

std::vector<std::string> adaptation_method_names() {
  std::vector<std::string> out;
  for (const auto& [n, m] : kMethods) out.emplace_back(n);
  return out;
}

Eigen::Matrix3d adaptation_cone_matrix(AdaptationMethod method) {
  Eigen::Matrix3d m;
  switch (method) {
    case AdaptationMethod::XyzScaling:
      m.setIdentity();
      break;
    case AdaptationMethod::VonKries:  // Hunt–Pointer–Estévez, normalised to D65
      m << 0.40024, 0.70760, -0.08081, -0.22630, 1.16532, 0.04570, 0.0, 0.0, 0.91822;
      break;
    case AdaptationMethod::Bradford:  // Lam (1985), linearised as in ICC v4
      m << 0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296;
      break;
    case AdaptationMethod::Cat02:  // CIE 159:2004 (CIECAM02)
      m << 0.7328, 0.4296, -0.1624, -0.7036, 1.6975, 0.0061, 0.0030, 0.0136, 0.9834;
      break;
    case AdaptationMethod::Cat16:  // Li et al., Color Res. Appl. 42 (2017) (CAM16)
      m << 0.401288, 0.650173, -0.051461, -0.250268, 1.204414, 0.045854, -0.002079, 0.048952, 0.953127;
      break;
  }
  return m;
}

Eigen::Matrix3d adaptation_matrix(AdaptationMethod method, const Eigen::Vector3d& source_white,
                                  const Eigen::Vector3d& destination_white) {
  const Eigen::Matrix3d m = adaptation_cone_matrix(method);
  const Eigen::Vector3d gain = (m * destination_white).cwiseQuotient(m * source_white);
  return m.inverse() * gain.asDiagonal() * m;
}

}  // namespace spax
