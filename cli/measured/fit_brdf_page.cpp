#include "cli/measured/fit_brdf_page.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "cli/demo_page.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

constexpr double kDeg = 180 / M_PI;
const char* kColours[3] = {"#2a5cc7", "#2a9a3c", "#c73a2a"};

// Up to three channels to draw: the bands nearest 450, 550 and 650 nm, or R, G, B, or Y.
std::vector<std::size_t> shown_channels(const BrdfMeasurement& m) {
  if (m.wavelengths.empty()) {
    std::vector<std::size_t> c;
    for (std::size_t i = 0; i < std::min<std::size_t>(m.channels.size(), 3); ++i) c.push_back(m.channels.size() == 3 ? 2 - i : i);
    return c;  // B, G, R: drawn in the blue, green, red of kColours
  }
  std::vector<std::size_t> c;
  for (double target : {450.0, 550.0, 650.0}) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < m.wavelengths.size(); ++i)
      if (std::abs(m.wavelengths[i] - target) < std::abs(m.wavelengths[best] - target)) best = i;
    if (std::find(c.begin(), c.end(), best) == c.end()) c.push_back(best);
  }
  return c;
}

double theta_of(const Eigen::Vector3d& v) { return std::acos(std::clamp(v.z(), -1.0, 1.0)); }
// Signed θs in the plane of incidence: positive on the specular side.
double signed_theta_s(const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) {
  const double side = wi.x() * wo.x() + wi.y() * wo.y();
  return (side <= 0 ? 1 : -1) * theta_of(wo);
}
bool in_plane(const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) {
  const Eigen::Vector2d a(wi.x(), wi.y()), b(wo.x(), wo.y());
  if (a.norm() < 1e-6 || b.norm() < 1e-6) return true;
  return std::abs(a.x() * b.y() - a.y() * b.x()) / (a.norm() * b.norm()) < 0.03;
}

std::string plane_plot(const BrdfMeasurement& plane, const BrdfFit& fit, double theta_i, const std::vector<std::size_t>& channels) {
  const double W = 360, H = 240, x0 = 48, y0 = 12, pw = W - x0 - 10, ph = H - y0 - 34;
  // log10 BRDF from the data's range (and the fit's peak).
  double lo = INFINITY, hi = -INFINITY;
  std::vector<std::size_t> pts;
  for (std::size_t i = 0; i < plane.points(); ++i)
    if (std::abs(theta_of(plane.wi[i]) - theta_i) < 0.5 / kDeg && in_plane(plane.wi[i], plane.wo[i])) pts.push_back(i);
  for (std::size_t i : pts)
    for (std::size_t c : channels) {
      const double v = plane.at(i, c);
      if (v > 0) lo = std::min(lo, std::log10(v)), hi = std::max(hi, std::log10(v));
    }
  const Eigen::Vector3d wi = plane.points() && !pts.empty() ? plane.wi[pts[0]] : Eigen::Vector3d(std::sin(theta_i), 0, std::cos(theta_i));
  const Eigen::Vector2d az = Eigen::Vector2d(wi.x(), wi.y()).norm() > 1e-9 ? Eigen::Vector2d(wi.x(), wi.y()).normalized() : Eigen::Vector2d(1, 0);
  auto direction = [&](double signed_theta) {  // in the plane: positive toward the mirror side
    const double s = std::sin(std::abs(signed_theta)) * (signed_theta >= 0 ? -1 : 1);
    return Eigen::Vector3d(s * az.x(), s * az.y(), std::cos(signed_theta));
  };
  std::vector<std::vector<std::pair<double, double>>> curves(channels.size());
  for (int d = -88; d <= 88; ++d) {
    const Eigen::Vector3d wo = direction(d / kDeg);
    for (std::size_t k = 0; k < channels.size(); ++k) {
      const double f = brdf_fit_value(fit, channels[k], wi, wo) / (M_PI * wi.z());
      if (f > 0) curves[k].push_back({d, std::log10(f)}), hi = std::max(hi, std::log10(f));
    }
  }
  if (!std::isfinite(lo)) lo = hi - 3;
  lo = std::max(std::floor(lo), hi - 6), hi = std::ceil(hi);
  if (hi <= lo) hi = lo + 1;
  auto X = [&](double deg) { return x0 + (deg + 90) / 180 * pw; };
  auto Y = [&](double l) { return y0 + (hi - std::clamp(l, lo, hi)) / (hi - lo) * ph; };
  std::string s = "<svg width=\"" + format_fixed(W, 0) + "\" height=\"" + format_fixed(H, 0) + "\" font-size=\"10\" font-family=\"sans-serif\">";
  s += "<rect x=\"" + format_fixed(x0, 0) + "\" y=\"" + format_fixed(y0, 0) + "\" width=\"" + format_fixed(pw, 0) + "\" height=\"" + format_fixed(ph, 0) + "\" fill=\"none\" stroke=\"#999\"/>";
  for (double l = lo; l <= hi + 1e-9; l += 1)
    s += "<text x=\"" + format_fixed(x0 - 4, 0) + "\" y=\"" + format_fixed(Y(l) + 3, 1) + "\" text-anchor=\"end\">1e" + std::to_string(std::lround(l)) + "</text>";
  for (int d = -90; d <= 90; d += 30)
    s += "<text x=\"" + format_fixed(X(d), 1) + "\" y=\"" + format_fixed(y0 + ph + 12, 0) + "\" text-anchor=\"middle\">" + std::to_string(d) + "</text>";
  s += "<text x=\"" + format_fixed(x0 + pw / 2, 0) + "\" y=\"" + format_fixed(H - 4, 0) + "\" text-anchor=\"middle\">θs in the plane of incidence, ° (mirror side positive); θi " +
       format_fixed(theta_i * kDeg, 0) + "°</text>";
  for (std::size_t k = 0; k < channels.size(); ++k) {
    std::string line;
    for (const auto& [d, l] : curves[k]) line += format_fixed(X(d), 1) + "," + format_fixed(Y(l), 1) + " ";
    s += "<polyline fill=\"none\" stroke=\"" + std::string(kColours[k % 3]) + "\" stroke-width=\"1.3\" points=\"" + line + "\"/>";
    for (std::size_t i : pts) {
      const double v = plane.at(i, channels[k]);
      if (v <= 0) continue;
      s += "<circle r=\"2\" fill=\"none\" stroke=\"" + std::string(kColours[k % 3]) + "\" cx=\"" + format_fixed(X(signed_theta_s(plane.wi[i], plane.wo[i]) * kDeg), 1) + "\" cy=\"" +
           format_fixed(Y(std::log10(v)), 1) + "\"/>";
    }
  }
  return s + "</svg>";
}

// Relative residual (mean over channels) of the fit at every point, over (θh, θd).
std::string residual_plot(const BrdfPoints& p, const BrdfFit& fit) {
  const double W = 400, H = 300, x0 = 40, y0 = 12, pw = 250, ph = H - y0 - 34;
  std::string s = "<svg width=\"" + format_fixed(W, 0) + "\" height=\"" + format_fixed(H, 0) + "\" font-size=\"10\" font-family=\"sans-serif\">";
  s += "<rect x=\"" + format_fixed(x0, 0) + "\" y=\"" + format_fixed(y0, 0) + "\" width=\"" + format_fixed(pw, 0) + "\" height=\"" + format_fixed(ph, 0) + "\" fill=\"#eee\"/>";
  for (std::size_t i = 0; i < p.points(); ++i) {
    const Eigen::Vector3d h = (p.wi[i] + p.wo[i]).normalized();
    const double th = theta_of(h), td = std::acos(std::clamp(p.wi[i].dot(h), -1.0, 1.0));
    double r = 0;
    for (std::size_t c = 0; c < p.channels; ++c) {
      const double y = p.value[i * p.channels + c];
      r += (brdf_fit_value(fit, c, p.wi[i], p.wo[i]) - y) / (std::max(y, 0.0) + fit.options.epsilon) / static_cast<double>(p.channels);
    }
    const double t = std::clamp(r, -1.0, 1.0);  // blue: the fit below the data; red: above
    const int red = static_cast<int>(t > 0 ? 255 : 255 * (1 + t)), blue = static_cast<int>(t < 0 ? 255 : 255 * (1 - t)), green = static_cast<int>(255 * (1 - std::abs(t)));
    s += "<circle r=\"1.8\" fill=\"rgb(" + std::to_string(red) + "," + std::to_string(green) + "," + std::to_string(blue) + ")\" cx=\"" + format_fixed(x0 + th / (M_PI / 2) * pw, 1) +
         "\" cy=\"" + format_fixed(y0 + ph - td / (M_PI / 2) * ph, 1) + "\"/>";
  }
  for (int d = 0; d <= 90; d += 30) {
    s += "<text x=\"" + format_fixed(x0 + d / 90.0 * pw, 1) + "\" y=\"" + format_fixed(y0 + ph + 12, 0) + "\" text-anchor=\"middle\">" + std::to_string(d) + "</text>";
    s += "<text x=\"" + format_fixed(x0 - 4, 0) + "\" y=\"" + format_fixed(y0 + ph - d / 90.0 * ph + 3, 1) + "\" text-anchor=\"end\">" + std::to_string(d) + "</text>";
  }
  s += "<text x=\"" + format_fixed(x0 + pw / 2, 0) + "\" y=\"" + format_fixed(H - 4, 0) + "\" text-anchor=\"middle\">θh, ° (up: θd, °)</text>";
  const char* legend[3][2] = {{"rgb(0,0,255)", "fit 100 % below"}, {"rgb(255,255,255)", "fit = measured"}, {"rgb(255,0,0)", "fit 100 % above"}};
  for (int k = 0; k < 3; ++k) {
    const double y = y0 + 10 + 16 * k;
    s += "<rect x=\"" + format_fixed(x0 + pw + 6, 0) + "\" y=\"" + format_fixed(y, 0) + "\" width=\"10\" height=\"10\" stroke=\"#999\" fill=\"" + legend[k][0] + "\"/>";
    s += "<text x=\"" + format_fixed(x0 + pw + 20, 0) + "\" y=\"" + format_fixed(y + 9, 0) + "\">" + legend[k][1] + "</text>";
  }
  return s + "</svg>";
}

}  // namespace

std::string fit_brdf_page(const BrdfMeasurement& plane, const BrdfMeasurement& all, const BrdfPoints& points, const std::vector<FittedModel>& fits) {
  const FittedModel& best = fits.front();
  const std::vector<std::size_t> channels = shown_channels(all);
  std::string html = demo_page_head("spax fit-brdf: " + html_escape(all.name.empty() ? all.source : all.name), "svg{margin:0 1em 1em 0}");
  html += "<h1>Fitted BRDF: " + html_escape(all.name.empty() ? all.source : all.name) + "</h1>";
  html += "<p>" + html_escape(all.source) + " (" + all.format + "), " + std::to_string(all.points()) + " points × " + std::to_string(all.channels.size()) +
          " channels. Metric: " + html_escape(brdf_metric_text(best.fit.options.epsilon)) + ".</p>";
  html += "<table><tr><th>model</th><th>Fresnel</th><th>rel. RMSE</th><th>starts</th></tr>";
  for (const FittedModel& f : fits)
    html += "<tr><td>" + f.name + "</td><td>" + (f.fit.options.fresnel ? "schlick" : "none") + "</td><td>" + format_fixed(f.fit.rel_rmse, 4) + "</td><td>" +
            std::to_string(f.fit.starts) + "</td></tr>";
  html += "</table><h2>" + best.name + (best.fit.options.fresnel ? " + Schlick" : "") + ": measured (circles) against fitted (lines), BRDF in 1/sr</h2><p>Channels: ";
  for (std::size_t k = 0; k < channels.size(); ++k)
    html += std::string(k ? ", " : "") + "<span style=\"color:" + kColours[k % 3] + "\">" + html_escape(all.channels[channels[k]]) + "</span>";
  html += "</p>";
  // Up to four incidence angles with points in the plane, spread over the range.
  std::map<long, int> thetas;
  for (std::size_t i = 0; i < plane.points(); ++i)
    if (in_plane(plane.wi[i], plane.wo[i])) ++thetas[std::lround(theta_of(plane.wi[i]) * kDeg)];
  std::vector<long> list;
  for (const auto& [t, n] : thetas)
    if (n >= 3) list.push_back(t);
  const std::size_t shown = std::min<std::size_t>(list.size(), 4);
  for (std::size_t k = 0; k < shown; ++k) {
    const long t = list[shown == 1 ? 0 : k * (list.size() - 1) / (shown - 1)];
    html += plane_plot(plane, best.fit, t / kDeg, channels);
  }
  if (shown == 0) html += "<p>No points lie in the plane of incidence.</p>";
  html += "<h2>Relative residual of every point over (θh, θd)</h2>" + residual_plot(points, best.fit);
  return html + "</body></html>\n";
}

}  // namespace spax::cli
