// Colour differences between two L*a*b* colours: CIE76, CIE94, CMC l:c and CIEDE2000.
// CIE94 and CMC are not symmetric: the first colour is the reference (standard).
#pragma once
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace spax {

// CIE 015:2004 §8.2.1 (ΔE*ab): Euclidean distance in L*a*b*.
double delta_e_76(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2);

// CIE 116-1995: kL = 1, K1 = 0.045, K2 = 0.015 (graphic arts) or kL = 2, K1 = 0.048, K2 = 0.014
// (textiles); SC = 1 + K1 C*1, SH = 1 + K2 C*1 from the reference colour.
enum class Cie94Application { GraphicArts, Textiles };
double delta_e_94(const Eigen::Vector3d& reference, const Eigen::Vector3d& sample,
                  Cie94Application application = Cie94Application::GraphicArts);

// CMC l:c (Clarke, McDonald & Rigg 1984; BS 6923, ISO 105-J03); 2:1 for acceptability, 1:1 for
// perceptibility.
double delta_e_cmc(const Eigen::Vector3d& reference, const Eigen::Vector3d& sample, double l = 2.0, double c = 1.0);

// CIEDE2000 (CIE 142-2001), implemented as in Sharma, Wu & Dalal, Color Res. Appl. 30 (2005),
// with the mean hue and ΔH conventions of that paper; parametric factors kL, kC, kH.
double delta_e_2000(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2, double kL = 1.0, double kC = 1.0,
                    double kH = 1.0);

// By formula name for the CLI: "76", "94" (graphic arts), "94t" (textiles), "cmc" (2:1),
// "cmc11" (1:1), "2000"; throws InputError otherwise.
double delta_e_by_formula(std::string_view formula, const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2);
void validate_delta_e_formula(std::string_view formula);

}  // namespace spax
