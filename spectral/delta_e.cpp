#include "spectral/delta_e.hpp"

#include <cmath>

#include "spectral/error.hpp"

namespace spax {
namespace {
constexpr double kDeg = M_PI / 180.0;

double hue_degrees(double a, double b) {
  if (a == 0 && b == 0) return 0;
  double h = std::atan2(b, a) / kDeg;
  return h < 0 ? h + 360.0 : h;
}

// ΔH*ab² = ΔE*ab² − ΔL*² − ΔC*², clamped at 0 against rounding.
double delta_h_squared(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double dC) {
  const double da = a.y() - b.y(), db = a.z() - b.z();
  return std::max(0.0, da * da + db * db - dC * dC);
}
}  // namespace

double delta_e_76(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2) { return (lab1 - lab2).norm(); }

double delta_e_94(const Eigen::Vector3d& reference, const Eigen::Vector3d& sample, Cie94Application application) {
  const bool textiles = application == Cie94Application::Textiles;
  const double kL = textiles ? 2.0 : 1.0, K1 = textiles ? 0.048 : 0.045, K2 = textiles ? 0.014 : 0.015;
  const double C1 = std::hypot(reference.y(), reference.z()), C2 = std::hypot(sample.y(), sample.z());
  const double dL = reference.x() - sample.x(), dC = C1 - C2;
  const double dH2 = delta_h_squared(reference, sample, dC);
  const double SC = 1.0 + K1 * C1, SH = 1.0 + K2 * C1;
  return std::sqrt((dL / kL) * (dL / kL) + (dC / SC) * (dC / SC) + dH2 / (SH * SH));
}

double delta_e_cmc(const Eigen::Vector3d& reference, const Eigen::Vector3d& sample, double l, double c) {
  const double L1 = reference.x();
  const double C1 = std::hypot(reference.y(), reference.z()), C2 = std::hypot(sample.y(), sample.z());
  const double H1 = hue_degrees(reference.y(), reference.z());
  const double dL = L1 - sample.x(), dC = C1 - C2;
  const double dH2 = delta_h_squared(reference, sample, dC);
  const double SL = L1 < 16.0 ? 0.511 : 0.040975 * L1 / (1.0 + 0.01765 * L1);
  const double SC = 0.0638 * C1 / (1.0 + 0.0131 * C1) + 0.638;
  const double C1_4 = C1 * C1 * C1 * C1;
  const double F = std::sqrt(C1_4 / (C1_4 + 1900.0));
  const double T = (H1 >= 164.0 && H1 <= 345.0) ? 0.56 + std::abs(0.2 * std::cos((H1 + 168.0) * kDeg))
                                                 : 0.36 + std::abs(0.4 * std::cos((H1 + 35.0) * kDeg));
  const double SH = SC * (F * T + 1.0 - F);
  return std::sqrt(std::pow(dL / (l * SL), 2) + std::pow(dC / (c * SC), 2) + dH2 / (SH * SH));
}

double delta_e_2000(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2, double kL, double kC, double kH) {
  const double L1 = lab1.x(), a1 = lab1.y(), b1 = lab1.z();
  const double L2 = lab2.x(), a2 = lab2.y(), b2 = lab2.z();
  const double C1 = std::hypot(a1, b1), C2 = std::hypot(a2, b2);
  const double Cbar = 0.5 * (C1 + C2);
  const double Cbar7 = std::pow(Cbar, 7);
  const double G = 0.5 * (1.0 - std::sqrt(Cbar7 / (Cbar7 + std::pow(25.0, 7))));
  const double a1p = (1.0 + G) * a1, a2p = (1.0 + G) * a2;
  const double C1p = std::hypot(a1p, b1), C2p = std::hypot(a2p, b2);
  const double h1p = hue_degrees(a1p, b1), h2p = hue_degrees(a2p, b2);

  const double dLp = L2 - L1, dCp = C2p - C1p;
  double dhp = 0;
  if (C1p * C2p != 0) {
    dhp = h2p - h1p;
    if (dhp > 180.0) dhp -= 360.0;
    if (dhp < -180.0) dhp += 360.0;
  }
  const double dHp = 2.0 * std::sqrt(C1p * C2p) * std::sin(0.5 * dhp * kDeg);

  const double Lbarp = 0.5 * (L1 + L2), Cbarp = 0.5 * (C1p + C2p);
  double hbarp = h1p + h2p;
  if (C1p * C2p != 0) {
    if (std::abs(h1p - h2p) <= 180.0) hbarp *= 0.5;
    else hbarp = (h1p + h2p < 360.0) ? 0.5 * (h1p + h2p + 360.0) : 0.5 * (h1p + h2p - 360.0);
  }
  const double T = 1.0 - 0.17 * std::cos((hbarp - 30.0) * kDeg) + 0.24 * std::cos(2.0 * hbarp * kDeg) +
                   0.32 * std::cos((3.0 * hbarp + 6.0) * kDeg) - 0.20 * std::cos((4.0 * hbarp - 63.0) * kDeg);
  const double dTheta = 30.0 * std::exp(-std::pow((hbarp - 275.0) / 25.0, 2));
  const double Cbarp7 = std::pow(Cbarp, 7);
  const double RC = 2.0 * std::sqrt(Cbarp7 / (Cbarp7 + std::pow(25.0, 7)));
  const double L50 = (Lbarp - 50.0) * (Lbarp - 50.0);
  const double SL = 1.0 + 0.015 * L50 / std::sqrt(20.0 + L50);
  const double SC = 1.0 + 0.045 * Cbarp;
  const double SH = 1.0 + 0.015 * Cbarp * T;
  const double RT = -std::sin(2.0 * dTheta * kDeg) * RC;
  const double tL = dLp / (kL * SL), tC = dCp / (kC * SC), tH = dHp / (kH * SH);
  return std::sqrt(tL * tL + tC * tC + tH * tH + RT * tC * tH);
}

void validate_delta_e_formula(std::string_view f) {
  if (f == "76" || f == "94" || f == "94t" || f == "cmc" || f == "cmc11" || f == "2000") return;
  throw InputError("unknown delta-E formula '" + std::string(f) + "' (use 76, 94, 94t, cmc, cmc11 or 2000)");
}

double delta_e_by_formula(std::string_view f, const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2) {
  validate_delta_e_formula(f);
  if (f == "76") return delta_e_76(lab1, lab2);
  if (f == "94") return delta_e_94(lab1, lab2, Cie94Application::GraphicArts);
  if (f == "94t") return delta_e_94(lab1, lab2, Cie94Application::Textiles);
  if (f == "cmc") return delta_e_cmc(lab1, lab2, 2.0, 1.0);
  if (f == "cmc11") return delta_e_cmc(lab1, lab2, 1.0, 1.0);
  return delta_e_2000(lab1, lab2);
}

}  // namespace spax
