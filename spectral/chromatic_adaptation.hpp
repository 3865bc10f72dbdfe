// Chromatic adaptation transforms (von Kries-type): XYZ scaling, von Kries (Hunt–Pointer–
// Estévez), Bradford, CAT02 (CIECAM02), CAT16 (CAM16); full adaptation, no degree D.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace spax {

enum class AdaptationMethod { XyzScaling, VonKries, Bradford, Cat02, Cat16 };

// xyz-scaling, von-kries, bradford, cat02, cat16; throws InputError otherwise.
AdaptationMethod adaptation_method_by_name(std::string_view name);
std::vector<std::string> adaptation_method_names();

// The cone-space matrix M of a method (XYZ → LMS-like responses).
Eigen::Matrix3d adaptation_cone_matrix(AdaptationMethod method);

// M⁻¹ diag(M w_dst / M w_src) M: maps colours seen under source_white to corresponding
// colours under destination_white (both XYZ, any common scale).
Eigen::Matrix3d adaptation_matrix(AdaptationMethod method, const Eigen::Vector3d& source_white,
                                  const Eigen::Vector3d& destination_white);

}  // namespace spax
