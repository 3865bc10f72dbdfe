// Measured BRDFs as point lists: a gonioreflectometer's points (ASTM E1392-style files, as the
// Cornell/Kodak gonioreflectometer writes them) and tabulated isotropic BRDFs (MERL's
// .binary) sampled onto points, each point a pair of directions and the BRDF in 1/sr per
// channel (bands at wavelengths, or R, G, B, or Y).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace spax {

struct BrdfMeasurement {
  std::string source;                 // the file
  std::string name;                   // the sample's name, when the file gives one
  std::string format;                 // "astm-e1392", "merl", "rgl-epfl"
  std::vector<std::string> channels;  // "400nm", ..., or "R", "G", "B", or "Y"
  std::vector<double> wavelengths;    // nm per channel when the channels are bands, else empty
  std::vector<Eigen::Vector3d> wi, wo;  // unit directions in the sample's frame (z = its normal)
  std::vector<double> brdf;           // points × channels, 1/sr
  std::size_t points() const { return wi.size(); }
  double at(std::size_t point, std::size_t channel) const { return brdf[point * channels.size() + channel]; }
};

// An ASTM E1392-style point list: header keywords (SAMPLE_NAME, NUM_POINTS, ...), then VARS
// naming the columns (theta_i, phi_i, theta_s, phi_s in radians, then <λ>nm, R/G/B or Y),
// then one point per line, comma- or space-separated, BRDF in 1/sr. The reflected direction's
// φ is absolute (the mirror direction of φi is φi + π). InputError with file and line for a
// missing column, a direction outside the hemisphere, a negative or non-finite value.
BrdfMeasurement read_astm_brdf(const std::filesystem::path& path);

// By content: an ASTM point list, a MERL table or an RGL-EPFL tensor file (both sampled onto
// points: merl_brdf.hpp, rgl_brdf.hpp).
BrdfMeasurement read_brdf_measurement(const std::filesystem::path& path);

}  // namespace spax
