#include "formats/measured/rgl_brdf.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include "spectral/error.hpp"

namespace spax {
namespace {

// A tabulated 2-D function on [0, 1]², bilinear between grid points, whose slices depend on up
// to three parameters (linear between their tabulated values). With `density`, each slice is
// normalised to integrate to 1 and its marginal-conditional CDFs are built, so a point of the
// warped domain can be mapped back to the unit square (invert).
class Tabulated2D {
public:
  Tabulated2D() = default;
  Tabulated2D(std::size_t nx, std::size_t ny, std::vector<double> values, std::vector<std::vector<double>> params, bool density)
      : nx_(nx), ny_(ny), values_(std::move(values)), params_(std::move(params)) {
    std::size_t slices = 1;
    strides_.assign(params_.size(), 0);
    for (std::size_t d = params_.size(); d-- > 0;) {
      strides_[d] = params_[d].size() > 1 ? slices : 0;
      slices *= params_[d].size();
    }
    if (!density) return;
    conditional_.assign(values_.size(), 0), marginal_.assign(slices * ny_, 0);
    for (std::size_t s = 0; s < slices; ++s) {
      double* v = values_.data() + s * nx_ * ny_;
      double* c = conditional_.data() + s * nx_ * ny_;
      double* m = marginal_.data() + s * ny_;
      for (std::size_t y = 0; y < ny_; ++y)  // trapezoids along x
        for (std::size_t x = 0; x + 1 < nx_; ++x) c[y * nx_ + x + 1] = c[y * nx_ + x] + 0.5 * (v[y * nx_ + x] + v[y * nx_ + x + 1]);
      for (std::size_t y = 0; y + 1 < ny_; ++y) m[y + 1] = m[y] + 0.5 * (c[y * nx_ + nx_ - 1] + c[(y + 1) * nx_ + nx_ - 1]);
      const double norm = m[ny_ - 1] > 0 ? 1 / m[ny_ - 1] : 0;
      for (std::size_t i = 0; i < nx_ * ny_; ++i) v[i] *= norm, c[i] *= norm;
      for (std::size_t y = 0; y < ny_; ++y) m[y] *= norm;
    }
  }

  // Bilinear in u (x along the first coordinate), multilinear in the parameters.
  double eval(Eigen::Vector2d u, const double* param) const {
    const Corners k = corners(param);
    std::size_t ix, iy;
    const Eigen::Vector2d w = cell(u, ix, iy);
    const std::size_t i = ix + iy * nx_, size = nx_ * ny_;
    const double v00 = lookup(values_, k, i, size), v10 = lookup(values_, k, i + 1, size), v01 = lookup(values_, k, i + nx_, size), v11 = lookup(values_, k, i + nx_ + 1, size);
    return (1 - w.y()) * ((1 - w.x()) * v00 + w.x() * v10) + w.y() * ((1 - w.x()) * v01 + w.x() * v11);
  }

  // The unit-square point that sampling maps to u: the CDFs at u within its bilinear patch.
  Eigen::Vector2d invert(Eigen::Vector2d u, const double* param) const {
    const Corners k = corners(param);
    std::size_t ix, iy;
    Eigen::Vector2d s = cell(u, ix, iy);
    const std::size_t size = nx_ * ny_, i = ix + iy * nx_;
    const double v00 = lookup(values_, k, i, size), v10 = lookup(values_, k, i + 1, size), v01 = lookup(values_, k, i + nx_, size), v11 = lookup(values_, k, i + nx_ + 1, size);
    const double c0 = (1 - s.y()) * v00 + s.y() * v01, c1 = (1 - s.y()) * v10 + s.y() * v11;
    s.x() *= c0 + 0.5 * s.x() * (c1 - c0);  // ∫ of the bilinear density across the patch so far
    s.x() += (1 - s.y()) * lookup(conditional_, k, i, size) + s.y() * lookup(conditional_, k, i + nx_, size);
    const std::size_t row = iy * nx_;
    const double r0 = lookup(conditional_, k, row + nx_ - 1, size), r1 = lookup(conditional_, k, row + 2 * nx_ - 1, size);
    s.x() /= (1 - s.y()) * r0 + s.y() * r1;
    s.y() *= r0 + 0.5 * s.y() * (r1 - r0);
    s.y() += lookup(marginal_, k, iy, ny_);
    return s;
  }

private:
  struct Corners {
    std::size_t base = 0;
    double w[3][2] = {{1, 0}, {1, 0}, {1, 0}};
  };
  Corners corners(const double* param) const {
    Corners k;
    for (std::size_t d = 0; d < params_.size(); ++d) {
      const std::vector<double>& v = params_[d];
      if (v.size() == 1) continue;
      std::size_t j = 0;  // the last tabulated value ≤ param, within [0, n − 2]
      while (j + 2 < v.size() && v[j + 1] <= param[d]) ++j;
      const double t = std::clamp((param[d] - v[j]) / (v[j + 1] - v[j]), 0.0, 1.0);
      k.w[d][0] = 1 - t, k.w[d][1] = t, k.base += strides_[d] * j;
    }
    return k;
  }
  double lookup(const std::vector<double>& a, const Corners& k, std::size_t index, std::size_t size) const {
    double sum = 0;
    const std::size_t n = params_.size();
    for (unsigned c = 0; c < (1u << n); ++c) {
      double w = 1;
      std::size_t slice = k.base;
      for (std::size_t d = 0; d < n; ++d) {
        const unsigned bit = (c >> d) & 1u;
        w *= k.w[d][bit], slice += bit * strides_[d];
      }
      if (w != 0) sum += w * a[slice * size + index];
    }
    return sum;
  }
  Eigen::Vector2d cell(Eigen::Vector2d u, std::size_t& ix, std::size_t& iy) const {
    const double x = std::max(u.x(), 0.0) * static_cast<double>(nx_ - 1), y = std::max(u.y(), 0.0) * static_cast<double>(ny_ - 1);
    ix = std::min(static_cast<std::size_t>(x), nx_ - 2), iy = std::min(static_cast<std::size_t>(y), ny_ - 2);
    return {x - static_cast<double>(ix), y - static_cast<double>(iy)};
  }

  std::size_t nx_ = 2, ny_ = 2;
  std::vector<double> values_, conditional_, marginal_;
  std::vector<std::vector<double>> params_;
  std::vector<std::size_t> strides_;
};

struct Field {
  std::uint8_t dtype = 0;
  std::vector<std::uint64_t> shape;
  std::string bytes;
  std::size_t count() const {
    std::size_t n = 1;
    for (auto s : shape) n *= s;
    return n;
  }
};

constexpr std::uint8_t kUInt8 = 1, kFloat32 = 10;

std::map<std::string, Field> read_tensor_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file + ": cannot be read");
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t p = 0;
  auto take = [&](std::size_t n, const char* what) {
    if (b.size() - p < n || p > b.size()) throw InputError(file + ": offset " + std::to_string(p) + ": the file ends inside " + what);
    const std::size_t at = p;
    p += n;
    return at;
  };
  auto u = [&](std::size_t n, const char* what) {
    std::uint64_t v = 0;
    std::memcpy(&v, b.data() + take(n, what), n);
    return v;
  };
  take(12, "the header");
  if (std::memcmp(b.data(), "tensor_file\0", 12) != 0) throw InputError(file + ": offset 0: not a Mitsuba tensor file (no 'tensor_file' header)");
  const auto major = u(1, "the version"), minor = u(1, "the version");
  if (major != 1 || minor != 0) throw InputError(file + ": offset 12: tensor file version " + std::to_string(major) + "." + std::to_string(minor) + ", not 1.0");
  const auto fields = u(4, "the field count");
  if (fields > 1024) throw InputError(file + ": offset 14: " + std::to_string(fields) + " fields");
  std::map<std::string, Field> out;
  for (std::uint64_t f = 0; f < fields; ++f) {
    const auto name_length = u(2, "a field's name");
    const std::string name = b.substr(take(name_length, "a field's name"), name_length);
    Field field;
    const auto ndim = u(2, "a field's rank");
    field.dtype = static_cast<std::uint8_t>(u(1, "a field's type"));
    const auto offset = u(8, "a field's offset");
    if (ndim > 8) throw InputError(file + ": field '" + name + "' has " + std::to_string(ndim) + " dimensions");
    std::uint64_t bytes = field.dtype == kFloat32 ? 4 : field.dtype == kUInt8 ? 1 : field.dtype == 5 ? 2 : 0;
    for (std::uint64_t d = 0; d < ndim; ++d) {
      field.shape.push_back(u(8, "a field's shape"));
      if (field.shape.back() > (std::uint64_t(1) << 32)) throw InputError(file + ": field '" + name + "': a dimension of " + std::to_string(field.shape.back()));
      bytes *= field.shape.back();
    }
    if (offset > b.size() || bytes > b.size() - offset)
      throw InputError(file + ": field '" + name + "' at offset " + std::to_string(offset) + " (" + std::to_string(bytes) + " bytes) runs past the end of the file (" +
                       std::to_string(b.size()) + " bytes)");
    field.bytes = b.substr(offset, bytes);
    out[name] = std::move(field);
  }
  return out;
}

std::vector<double> floats(const std::string& file, const std::map<std::string, Field>& t, const std::string& name, std::size_t rank) {
  const auto it = t.find(name);
  if (it == t.end()) throw InputError(file + ": no field '" + name + "' (not an RGL-EPFL RGB BRDF)");
  if (it->second.dtype != kFloat32 || it->second.shape.size() != rank)
    throw InputError(file + ": field '" + name + "' is not a float32 array of rank " + std::to_string(rank));
  std::vector<double> v(it->second.count());
  for (std::size_t i = 0; i < v.size(); ++i) {
    float x;
    std::memcpy(&x, it->second.bytes.data() + 4 * i, 4);
    if (!std::isfinite(x)) throw InputError(file + ": field '" + name + "' holds a value that is not finite (element " + std::to_string(i) + ")");
    v[i] = x;
  }
  return v;
}

double theta_to_u(double theta) { return std::sqrt(theta * (2 / M_PI)); }
double phi_to_u(double phi) { return (phi + M_PI) / (2 * M_PI); }

}  // namespace

struct RglBrdf::Data {
  Tabulated2D ndf, sigma, vndf, slices;  // slices: rgb (channel index 0, 1, 2) or spectra (by wavelength)
  bool isotropic = true, rgb = true;
  std::string description;
  std::vector<std::string> channels;
  std::vector<double> wavelengths, channel_params;
};

RglBrdf::~RglBrdf() = default;
RglBrdf::RglBrdf(RglBrdf&&) noexcept = default;
const std::string& RglBrdf::description() const { return data_->description; }
const std::vector<std::string>& RglBrdf::channels() const { return data_->channels; }
const std::vector<double>& RglBrdf::wavelengths() const { return data_->wavelengths; }

bool looks_like_rgl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char h[12] = {};
  in.read(h, 12);
  return in && std::memcmp(h, "tensor_file\0", 12) == 0;
}

RglBrdf::RglBrdf(const std::filesystem::path& path) : data_(std::make_unique<Data>()) {
  const std::string file = path.string();
  const auto t = read_tensor_file(path);
  data_->rgb = t.count("rgb") > 0;
  if (!data_->rgb && !(t.count("spectra") && t.count("wavelengths")))
    throw InputError(file + ": neither an rgb field nor spectra and wavelengths (not an RGL-EPFL BRDF)");
  const std::vector<double> theta_i = floats(file, t, "theta_i", 1), phi_i = floats(file, t, "phi_i", 1);
  const std::vector<double> ndf = floats(file, t, "ndf", 2), sigma = floats(file, t, "sigma", 2), vndf = floats(file, t, "vndf", 4);
  const std::string slice_field = data_->rgb ? "rgb" : "spectra";
  const std::vector<double> slices = floats(file, t, slice_field, 5);
  const auto& sn = t.at("ndf").shape;
  const auto& ss = t.at("sigma").shape;
  const auto& sv = t.at("vndf").shape;
  const auto& sr = t.at(slice_field).shape;
  if (data_->rgb) {
    data_->channels = {"R", "G", "B"}, data_->channel_params = {0, 1, 2};
  } else {
    data_->wavelengths = data_->channel_params = floats(file, t, "wavelengths", 1);
    for (std::size_t i = 0; i < data_->wavelengths.size(); ++i) {
      if (i && !(data_->wavelengths[i] > data_->wavelengths[i - 1])) throw InputError(file + ": the wavelengths do not ascend");
      data_->channels.push_back(format_number(data_->wavelengths[i]) + "nm");
    }
  }
  if (sv[0] != phi_i.size() || sv[1] != theta_i.size() || sr[0] != phi_i.size() || sr[1] != theta_i.size() || sr[2] != data_->channels.size() ||
      theta_i.size() < 2 || sn[0] < 2 || sn[1] < 2 || ss[0] < 2 || ss[1] < 2 || sv[2] < 2 || sv[3] < 2 || sr[3] < 2 || sr[4] < 2)
    throw InputError(file + ": the fields' shapes do not fit together (vndf and " + slice_field + " must be phi_i x theta_i x ..., " + slice_field + " with " +
                     std::to_string(data_->channels.size()) + " channels)");
  data_->isotropic = phi_i.size() <= 2;
  if (!data_->isotropic) throw InputError(file + ": an anisotropic RGL BRDF (" + std::to_string(phi_i.size()) + " values of phi_i); spax reads the isotropic ones");
  if (auto d = t.find("description"); d != t.end()) data_->description = d->second.bytes.c_str();
  data_->ndf = Tabulated2D(sn[1], sn[0], ndf, {}, false);
  data_->sigma = Tabulated2D(ss[1], ss[0], sigma, {}, false);
  data_->vndf = Tabulated2D(sv[3], sv[2], vndf, {phi_i, theta_i}, true);
  data_->slices = Tabulated2D(sr[4], sr[3], slices, {phi_i, theta_i, data_->channel_params}, false);
}

Eigen::VectorXd RglBrdf::brdf(const Eigen::Vector3d& light, const Eigen::Vector3d& view) const {
  // The authors' convention: wi toward the viewer, and their eval gives f_r cos θ of the light.
  const Eigen::Vector3d& wi = view;
  const Eigen::Vector3d& wo = light;
  const auto n = static_cast<Eigen::Index>(data_->channels.size());
  if (wi.z() <= 0 || wo.z() <= 0) return Eigen::VectorXd::Zero(n);
  const Eigen::Vector3d wm = (wi + wo).normalized();
  const double theta_i = std::acos(std::clamp(wi.z(), -1.0, 1.0)), phi_i = std::atan2(wi.y(), wi.x());
  const double theta_m = std::acos(std::clamp(wm.z(), -1.0, 1.0)), phi_m = std::atan2(wm.y(), wm.x());
  const Eigen::Vector2d u_wi(theta_to_u(theta_i), phi_to_u(phi_i));
  Eigen::Vector2d u_wm(theta_to_u(theta_m), phi_to_u(data_->isotropic ? phi_m - phi_i : phi_m));
  u_wm.y() -= std::floor(u_wm.y());
  const double params[3] = {phi_i, theta_i, 0};
  const Eigen::Vector2d sample = data_->vndf.invert(u_wm, params);
  const double scale = data_->ndf.eval(u_wm, params) / (4 * data_->sigma.eval(u_wi, params));
  Eigen::VectorXd f(n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const double p[3] = {phi_i, theta_i, data_->channel_params[static_cast<std::size_t>(c)]};
    const double v = data_->slices.eval(sample, p);
    f[c] = (data_->rgb ? std::max(0.0, v) : v) * scale;  // RGB: negative = out of the sRGB gamut, clipped as the authors do
  }
  return f / wo.z();
}

BrdfMeasurement rgl_measurement(const RglBrdf& brdf, const std::string& source) {
  BrdfMeasurement m;
  m.source = source, m.format = "rgl-epfl", m.name = brdf.description(), m.channels = brdf.channels(), m.wavelengths = brdf.wavelengths();
  auto dir = [](double t, double p) { return Eigen::Vector3d(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)); };
  const double deg = M_PI / 180;
  for (int ti = 0; ti <= 80; ti += 5)
    for (int tv = 0; tv <= 85; tv += 5)
      for (int pv = 0; pv < 360; pv += (tv == 0 ? 360 : 10)) {
        const Eigen::Vector3d light = dir(ti * deg, 0), view = dir(tv * deg, pv * deg);
        const Eigen::VectorXd f = brdf.brdf(light, view);
        m.wi.push_back(light), m.wo.push_back(view);
        m.brdf.insert(m.brdf.end(), f.data(), f.data() + f.size());
      }
  return m;
}

}  // namespace spax
