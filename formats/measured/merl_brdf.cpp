#include "formats/measured/merl_brdf.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "formats/base/atomic_file.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

constexpr std::uintmax_t kMerlBytes = 12 + 3 * kMerlCells * sizeof(double);

int clamp_index(double v, int n) { return std::clamp(static_cast<int>(v), 0, n - 1); }

// Rusinkiewicz's half/difference angles: h = (wi + wo)/|.|; d = wi turned by −φh about the
// normal, then by −θh about the binormal.
void half_diff(const Eigen::Vector3d& wi, const Eigen::Vector3d& wo, double& theta_h, double& theta_d, double& phi_d) {
  const Eigen::Vector3d h = (wi + wo).normalized();
  theta_h = std::acos(std::clamp(h.z(), -1.0, 1.0));
  const double phi_h = std::atan2(h.y(), h.x());
  const Eigen::Vector3d d = Eigen::AngleAxisd(-theta_h, Eigen::Vector3d::UnitY()) * (Eigen::AngleAxisd(-phi_h, Eigen::Vector3d::UnitZ()) * wi);
  theta_d = std::acos(std::clamp(d.z(), -1.0, 1.0));
  phi_d = std::atan2(d.y(), d.x());
}

}  // namespace

bool looks_like_merl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::int32_t dims[3] = {};
  in.read(reinterpret_cast<char*>(dims), sizeof dims);
  return in && dims[0] == kMerlThetaH && dims[1] == kMerlThetaD && dims[2] == kMerlPhiD;
}

MerlTable read_merl(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file + ": cannot be read");
  std::int32_t dims[3] = {};
  in.read(reinterpret_cast<char*>(dims), sizeof dims);
  if (!in) throw InputError(file + ": offset 0: shorter than MERL's 12-byte header");
  if (dims[0] != kMerlThetaH || dims[1] != kMerlThetaD || dims[2] != kMerlPhiD)
    throw InputError(file + ": offset 0: dimensions " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
                     ", not MERL's 90 x 90 x 180");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size != kMerlBytes)
    throw InputError(file + ": " + std::to_string(size) + " bytes, not the " + std::to_string(kMerlBytes) + " of a MERL table (12-byte header, 3 planes of doubles)");
  MerlTable t;
  t.values.resize(3 * kMerlCells);
  in.read(reinterpret_cast<char*>(t.values.data()), static_cast<std::streamsize>(t.values.size() * sizeof(double)));
  if (!in) throw InputError(file + ": offset 12: the planes could not be read");
  for (std::size_t i = 0; i < t.values.size(); ++i)
    if (!std::isfinite(t.values[i])) throw InputError(file + ": offset " + std::to_string(12 + i * 8) + ": a value that is not finite");
  return t;
}

void write_merl(const std::filesystem::path& path, const MerlTable& table) {
  if (table.values.size() != 3 * kMerlCells) throw std::invalid_argument("write_merl: a table of the wrong size");
  std::string bytes(kMerlBytes, '\0');
  const std::int32_t dims[3] = {kMerlThetaH, kMerlThetaD, kMerlPhiD};
  std::memcpy(bytes.data(), dims, sizeof dims);
  std::memcpy(bytes.data() + 12, table.values.data(), table.values.size() * sizeof(double));
  write_file_atomically(path, bytes);
}

std::size_t merl_cell(const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) {
  double theta_h, theta_d, phi_d;
  half_diff(wi, wo, theta_h, theta_d, phi_d);
  if (phi_d < 0) phi_d += M_PI;  // reciprocity: unchanged under φd → φd + π
  const int ih = theta_h <= 0 ? 0 : clamp_index(std::sqrt(theta_h / (M_PI / 2)) * kMerlThetaH, kMerlThetaH);
  const int id = clamp_index(theta_d / (M_PI / 2) * kMerlThetaD, kMerlThetaD);
  const int ip = clamp_index(phi_d / M_PI * kMerlPhiD, kMerlPhiD);
  return static_cast<std::size_t>(ip) + static_cast<std::size_t>(id) * kMerlPhiD + static_cast<std::size_t>(ih) * kMerlPhiD * kMerlThetaD;
}

Eigen::Vector3d merl_lookup(const MerlTable& table, const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) {
  const std::size_t c = merl_cell(wi, wo);
  return {table.values[c] * kMerlScale[0], table.values[c + kMerlCells] * kMerlScale[1], table.values[c + 2 * kMerlCells] * kMerlScale[2]};
}

void merl_cell_directions(int ih, int id, int ip, Eigen::Vector3d& wi, Eigen::Vector3d& wo) {
  // A quarter into the cell in each index, so rounding cannot move it to a neighbour.
  const double uh = (ih + 0.25) / kMerlThetaH;
  const double theta_h = uh * uh * (M_PI / 2), theta_d = (id + 0.25) / kMerlThetaD * (M_PI / 2), phi_d = (ip + 0.25) / kMerlPhiD * M_PI;
  const Eigen::Vector3d d(std::sin(theta_d) * std::cos(phi_d), std::sin(theta_d) * std::sin(phi_d), std::cos(theta_d));
  // The inverse of half_diff with φh = 0: turn by θh about the binormal.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(theta_h, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d h = r * Eigen::Vector3d::UnitZ();
  wi = r * d;
  wo = 2 * wi.dot(h) * h - wi;
}

MerlTable merl_table(const std::function<Eigen::Vector3d(const Eigen::Vector3d&, const Eigen::Vector3d&)>& f) {
  MerlTable t;
  t.values.assign(3 * kMerlCells, -1.0);
  for (int ih = 0; ih < kMerlThetaH; ++ih)
    for (int id = 0; id < kMerlThetaD; ++id)
      for (int ip = 0; ip < kMerlPhiD; ++ip) {
        Eigen::Vector3d wi, wo;
        merl_cell_directions(ih, id, ip, wi, wo);
        if (wi.z() <= 0 || wo.z() <= 0) continue;  // no data below the horizon, as in MERL's files
        const Eigen::Vector3d v = f(wi, wo);
        const std::size_t c = static_cast<std::size_t>(ip) + static_cast<std::size_t>(id) * kMerlPhiD + static_cast<std::size_t>(ih) * kMerlPhiD * kMerlThetaD;
        for (int k = 0; k < 3; ++k) t.values[c + k * kMerlCells] = v[k] / kMerlScale[k];
      }
  return t;
}

BrdfMeasurement merl_measurement(const MerlTable& table, const std::string& source, int stride) {
  BrdfMeasurement m;
  m.source = source, m.format = "merl", m.channels = {"R", "G", "B"};
  for (int ih = 0; ih < kMerlThetaH; ++ih)
    for (int id = 0; id < kMerlThetaD; id += stride)
      for (int ip = 0; ip < kMerlPhiD; ip += 2 * stride) {
        Eigen::Vector3d wi, wo;
        merl_cell_directions(ih, id, ip, wi, wo);
        if (wi.z() <= 1e-3 || wo.z() <= 1e-3) continue;
        const Eigen::Vector3d v = merl_lookup(table, wi, wo);
        if (v.minCoeff() < 0) continue;
        m.wi.push_back(wi), m.wo.push_back(wo);
        m.brdf.insert(m.brdf.end(), {v[0], v[1], v[2]});
      }
  if (m.points() == 0) throw InputError(source + ": the MERL table holds no data above the horizon");
  return m;
}

}  // namespace spax
