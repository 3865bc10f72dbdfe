#include "cli/audit_report.hpp"

#include <algorithm>
#include <cstdio>

#include "cli/display_output.hpp"
#include "cli/number_arguments.hpp"
#include "formats/base/atomic_file.hpp"
#include "formats/images/image_output.hpp"
#include "formats/base/json.hpp"
#include "render/scene/false_colour.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

constexpr double kMapMax = 10.0;  // ΔE00 at the top of the false-colour scale

std::string file_stem(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// The SPD as an inline SVG line plot, normalised to its maximum over 380..780 nm.
std::string spd_svg(const SampledSpectrum& spd) {
  const double w = 360, h = 140, x0 = 30, y0 = 10, pw = w - 40, ph = h - 35;
  double peak = 0;
  for (int nm = 380; nm <= 780; ++nm) peak = std::max(peak, spd.at(nm, Extrapolation::Zero));
  std::string points;
  for (int nm = 380; nm <= 780; ++nm) {
    const double x = x0 + (nm - 380) / 400.0 * pw, y = y0 + ph * (1 - (peak > 0 ? spd.at(nm, Extrapolation::Zero) / peak : 0));
    points += format_fixed(x, 1) + "," + format_fixed(y, 1) + " ";
  }
  std::string svg = "<svg width=\"" + format_fixed(w, 0) + "\" height=\"" + format_fixed(h, 0) + "\" viewBox=\"0 0 " + format_fixed(w, 0) + " " + format_fixed(h, 0) +
                    "\"><rect x=\"" + format_fixed(x0, 0) + "\" y=\"" + format_fixed(y0, 0) + "\" width=\"" + format_fixed(pw, 0) + "\" height=\"" +
                    format_fixed(ph, 0) + "\" fill=\"none\" stroke=\"#999\"/>";
  for (int nm = 400; nm <= 750; nm += 50) {
    const double x = x0 + (nm - 380) / 400.0 * pw;
    svg += "<text x=\"" + format_fixed(x, 1) + "\" y=\"" + format_fixed(y0 + ph + 14, 0) + "\" font-size=\"10\" text-anchor=\"middle\">" +
           std::to_string(nm) + "</text>";
  }
  svg += "<text x=\"" + format_fixed(x0 + pw / 2, 0) + "\" y=\"" + format_fixed(h - 2, 0) + "\" font-size=\"10\" text-anchor=\"middle\">wavelength (nm), relative power</text>";
  svg += "<polyline fill=\"none\" stroke=\"#c33\" stroke-width=\"1.5\" points=\"" + points + "\"/></svg>";
  return svg;
}

void stats_json(Json& j, const DeltaEStats& s) {
  j.begin_object().key("mean").value(s.mean).key("median").value(s.median).key("p95").value(s.p95).key("max").value(s.max);
  j.key("pixels").value(static_cast<double>(s.pixels)).end_object();
}

}  // namespace

std::string audit_json(const AuditReport& r) {
  Json j;
  j.begin_object().key("material").value(r.material).key("rgb_space").value(r.rgb_space).key("rgb_method").value(r.rgb_method);
  j.key("geometry").begin_object().key("light_theta_deg").value(r.light_theta_deg).key("view_theta_deg").value(r.view_theta_deg);
  j.key("reference").value("spectral render, CIE 1931, L*a*b* relative to a white diffuser in the same scene").end_object();
  j.key("illuminants").begin_array();
  for (const auto& a : r.illuminants) {
    j.begin_object().key("name").value(a.name).key("deltaE00");
    stats_json(j, a.stats);
    j.key(r.patches ? "patches" : "regions").begin_array();
    for (const auto& region : a.regions) {
      j.begin_object().key("name").value(region.name).key("deltaE00").value(region.delta_e.mean);
      j.key("deltaE00_max").value(region.delta_e.max).key("pixels").value(static_cast<double>(region.delta_e.pixels)).end_object();
    }
    j.end_array().end_object();
  }
  j.end_array().end_object();
  return j.str() + "\n";
}

void write_audit_report(const std::filesystem::path& dir, const AuditReport& r) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": cannot create the output folder");
  const DisplayTransform display;
  std::string html =
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>spax audit: " + html_escape(r.material) +
      "</title><style>body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:collapse;margin:.5em 0}"
      "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}th:first-child,td:first-child{text-align:left}"
      "figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}figcaption{font-size:90%}img{max-width:420px;image-rendering:pixelated}"
      "</style></head><body><h1>Colour audit: " + html_escape(r.material) + "</h1><p>Reference: the spectral render (CIE 1931 observer). "
      "Compared: an RGB pipeline in <b>" + html_escape(r.rgb_space) + "</b>, method <b>" + html_escape(r.rgb_method) +
      "</b>. Light at " + format_fixed(r.light_theta_deg, 0) + "°, view at " + format_fixed(r.view_theta_deg, 0) +
      "°. ΔE00 per pixel, with L*a*b* relative to a white diffuser in the same scene. Display images are white-balanced to D65 (Bradford).</p>"
      "<table><tr><th>illuminant</th><th>mean ΔE00</th><th>median</th><th>p95</th><th>max</th></tr>";
  for (const auto& a : r.illuminants)
    html += "<tr><td><a href=\"#" + file_stem(a.name) + "\">" + html_escape(a.name) + "</a></td><td>" + format_fixed(a.stats.mean) + "</td><td>" +
            format_fixed(a.stats.median) + "</td><td>" + format_fixed(a.stats.p95) + "</td><td>" + format_fixed(a.stats.max) + "</td></tr>";
  html += "</table>";
  const bool regions = std::any_of(r.illuminants.begin(), r.illuminants.end(), [](const IlluminantAudit& a) { return !a.regions.empty(); });
  if (!regions) html += "<p>No regions: the material names none (a scanned material has none), so the figures are over the whole image.</p>";
  for (const auto& a : r.illuminants) {
    const std::string stem = file_stem(a.name);
    write_png(dir / (stem + "_spectral.png"), a.spectral.width, a.spectral.height, display_pixels(a.spectral, display));
    write_png(dir / (stem + "_rgb.png"), a.rgb.width, a.rgb.height, display_pixels(a.rgb, display));
    const FalseColourImage map = false_colour_map(a.spectral.width, a.spectral.height, a.delta_e, a.valid, kMapMax, 2.0, "dE00");
    write_png(dir / (stem + "_de00.png"), map.width, map.height, map.rgb);
    html += "<h2 id=\"" + stem + "\">" + html_escape(a.name) + "</h2>";
    html += "<figure><img src=\"" + stem + "_spectral.png\"><figcaption>spectral (reference)</figcaption></figure>";
    html += "<figure><img src=\"" + stem + "_rgb.png\"><figcaption>RGB pipeline</figcaption></figure>";
    html += "<figure><img src=\"" + stem + "_de00.png\"><figcaption>ΔE00, 0–" + format_fixed(kMapMax, 0) + "</figcaption></figure>";
    html += "<figure>" + spd_svg(a.spd) + "<figcaption>SPD of " + html_escape(a.name) + "</figcaption></figure>";
    if (a.regions.empty()) continue;  // said once, above
    html += std::string("<table><tr><th>") + (r.patches ? "patch" : "region") + "</th><th>mean ΔE00</th><th>median</th><th>p95</th><th>max</th><th>pixels</th></tr>";
    for (const auto& region : a.regions)
      html += "<tr><td>" + html_escape(region.name) + "</td><td>" + format_fixed(region.delta_e.mean) + "</td><td>" + format_fixed(region.delta_e.median) +
              "</td><td>" + format_fixed(region.delta_e.p95) + "</td><td>" + format_fixed(region.delta_e.max) + "</td><td>" +
              std::to_string(region.delta_e.pixels) + "</td></tr>";
    html += "</table>";
  }
  html += "</body></html>\n";
  write_file_atomically(dir / "index.html", html);
  write_file_atomically(dir / "audit.json", audit_json(r));
}

}  // namespace spax::cli
