#include "formats/capture/capture_manifest.hpp"

#include <Eigen/LU>

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "formats/base/atomic_file.hpp"
#include "formats/base/text_lines.hpp"
#include "formats/base/xml_tree.hpp"
#include "render/device/gray_code.hpp"
#include "render/device/holder_markers.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

using detail::shortest_number;

std::string numbers(const double* v, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) out += ' ';
    out += shortest_number(v[i]);
  }
  return out;
}
std::string numbers(const std::vector<double>& v) { return numbers(v.data(), v.size()); }

std::string spectrum_xml(const char* tag, const SampledSpectrum& s) {
  return std::string("<") + tag + " nm=\"" + numbers(s.wavelengths) + "\" values=\"" + numbers(s.values) + "\"/>";
}

std::string pose_xml(const Pose& p) {
  double r[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = p.rotation(i, j);
  std::string out = "<pose r=\"";
  out.append(numbers(r, 9)).append("\" t_mm=\"").append(numbers(p.translation.data(), 3)).append("\"/>");
  return out;
}

// Collects every problem of a manifest, so the user fixes them all in one go.
class Checker {
public:
  explicit Checker(std::string source) : source_(std::move(source)) {}
  void problem(const XmlNode& node, const std::string& what) { problems_.push_back("  line " + std::to_string(node.line) + ": " + what); }
  void finish() const {
    if (problems_.empty()) return;
    std::string message = source_ + ": " + std::to_string(problems_.size()) + (problems_.size() == 1 ? " problem" : " problems") + ":";
    for (const auto& p : problems_) message += "\n" + p;
    throw InputError(message);
  }

  std::string text(const XmlNode& n, const char* key, const std::string& who) {
    if (const std::string* v = n.attribute(key)) return *v;
    problem(n, who + ": missing " + key);
    return "";
  }
  // A finite number within [lo, hi] (or above lo when open_lo); NaN when wrong (after a problem).
  double real(const XmlNode& n, const char* key, const std::string& who, double lo, double hi, bool open_lo = false) {
    const std::string* v = n.attribute(key);
    if (!v) {
      problem(n, who + ": missing " + key);
      return NAN;
    }
    double x = 0;
    if (!detail::parse_finite(*v, x)) {
      problem(n, who + ": " + key + " = '" + *v + "' is not a finite number");
      return NAN;
    }
    if (x < lo || x > hi || (open_lo && x == lo)) {
      problem(n, who + ": " + key + " = " + *v + " is outside " + (open_lo ? "(" : "[") + shortest_number(lo) + ", " +
                     shortest_number(hi) + "]");
      return NAN;
    }
    return x;
  }
  std::vector<double> list(const XmlNode& n, const char* key, const std::string& who, std::size_t count = 0) {
    std::vector<double> out;
    const std::string* v = n.attribute(key);
    if (!v) {
      problem(n, who + ": missing " + key);
      return out;
    }
    std::istringstream in(*v);
    std::string token;
    while (in >> token) {
      double x = 0;
      if (!detail::parse_finite(token, x)) {
        problem(n, who + ": " + key + ": '" + token + "' is not a finite number");
        return {};
      }
      out.push_back(x);
    }
    if (count && out.size() != count) problem(n, who + ": " + key + " needs " + std::to_string(count) + " numbers, has " + std::to_string(out.size()));
    return out;
  }
  SampledSpectrum spectrum(const XmlNode& parent, const char* tag, const std::string& who, double lo, double hi) {
    SampledSpectrum s;
    s.name = who;
    const XmlNode* n = parent.child(tag);
    if (!n) {
      problem(parent, who + ": missing <" + tag + ">");
      return s;
    }
    s.wavelengths = list(*n, "nm", who + " " + tag);
    s.values = list(*n, "values", who + " " + tag);
    if (s.wavelengths.empty() || s.wavelengths.size() != s.values.size()) {
      problem(*n, who + ": <" + tag + "> needs as many values as wavelengths, at least one");
      return s;
    }
    for (std::size_t k = 0; k < s.wavelengths.size(); ++k) {
      if (k && !(s.wavelengths[k] > s.wavelengths[k - 1])) {
        problem(*n, who + ": <" + tag + "> wavelengths must increase");
        break;
      }
      if (s.values[k] < lo || s.values[k] > hi) {
        problem(*n, who + ": <" + tag + "> value " + shortest_number(s.values[k]) + " at " + shortest_number(s.wavelengths[k]) +
                        " nm is outside [" + shortest_number(lo) + ", " + shortest_number(hi) + "]");
        break;
      }
    }
    return s;
  }
  Pose pose(const XmlNode& parent, const std::string& who) {
    Pose p;
    const XmlNode* n = parent.child("pose");
    if (!n) {
      problem(parent, who + ": missing <pose>");
      return p;
    }
    const std::vector<double> r = list(*n, "r", who + " pose", 9), t = list(*n, "t_mm", who + " pose", 3);
    if (r.size() == 9 && t.size() == 3) {
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) p.rotation(i, j) = r[3 * i + j];
      p.translation = Eigen::Vector3d(t[0], t[1], t[2]);
      const double orthogonality = (p.rotation * p.rotation.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      if (orthogonality > 1e-6 || p.rotation.determinant() < 0)
        problem(*n, who + ": pose rotation is not a rotation (R Rᵀ ≠ I or det < 0)");
    }
    return p;
  }
  void unique(const XmlNode& n, std::set<std::string>& seen, const std::string& id, const char* kind) {
    if (id.empty()) problem(n, std::string(kind) + " without an id");
    else if (!seen.insert(id).second) problem(n, std::string(kind) + " id '" + id + "' appears twice");
  }

private:
  std::string source_;
  std::vector<std::string> problems_;
};

}  // namespace

std::string capture_manifest_xml(const Capture& c) {
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<capture major=\"" + std::to_string(kCaptureMajor) + "\" minor=\"" +
                  std::to_string(kCaptureMinor) + "\" device=\"" + xml_escape(c.device) + "\" holder_mm=\"" + shortest_number(c.holder_mm) + "\"" +
                  (c.truth.empty() ? "" : " truth=\"" + xml_escape(c.truth) + "\"") +
                  (c.frames_folder.empty() ? "" : " frames=\"" + xml_escape(c.frames_folder) + "\"") + ">\n";
  for (const CaptureCamera& k : c.cameras) {
    x += "  <camera id=\"" + xml_escape(k.id) + "\" width=\"" + std::to_string(k.width) + "\" height=\"" + std::to_string(k.height) +
         "\" focal_px=\"" + shortest_number(k.focal_px) + "\" cx=\"" + shortest_number(k.cx) + "\" cy=\"" + shortest_number(k.cy) +
         "\" k1=\"" + shortest_number(k.k1) + "\" k2=\"" + shortest_number(k.k2) + "\" pixel_um=\"" + shortest_number(k.pixel_um) + "\" vignetting=\"" +
         shortest_number(k.vignetting) + "\"" + (k.white_e_per_s > 0 ? " white_e_per_s=\"" + shortest_number(k.white_e_per_s) + "\"" : "") + ">\n";
    x += "    " + pose_xml(k.pose) + "\n";
    const SensorModel& s = k.sensor;
    const std::string noise =
        s.noise_known() ? " gain_e_per_dn=\"" + shortest_number(s.gain) + "\" read_noise_e=\"" + shortest_number(s.read_noise) + "\"" : "";
    x += "    <sensor" + noise + " dark_current_e_per_s=\"" + shortest_number(s.dark_current) + "\" black_level_dn=\"" + shortest_number(s.black_level) +
         "\" full_well_e=\"" + shortest_number(s.full_well) + "\" adc_bits=\"" + std::to_string(s.adc_bits) + "\"/>\n";
    x += "    " + spectrum_xml("qe", k.qe) + "\n  </camera>\n";
  }
  x += "  <turntable angles_deg=\"" + numbers(c.turntable_deg) + "\"";
  if (c.turntable_axis.point != Eigen::Vector3d::Zero() || c.turntable_axis.direction != Eigen::Vector3d::UnitZ())
    x += " axis_point_mm=\"" + numbers(c.turntable_axis.point.data(), 3) + "\" axis_direction=\"" + numbers(c.turntable_axis.direction.data(), 3) + "\"";
  x += "/>\n";
  for (const CaptureLight& l : c.lights)
    x += "  <light id=\"" + xml_escape(l.id) + "\" kind=\"" + xml_escape(l.kind) + "\" position_mm=\"" + numbers(l.position.data(), 3) +
         "\" intensity=\"" + shortest_number(l.intensity) + "\">" + spectrum_xml("spd", l.spd) + "</light>\n";
  for (const CaptureFilter& f : c.filters)
    x += "  <filter id=\"" + xml_escape(f.id) + "\" centre_nm=\"" + shortest_number(f.centre_nm) + "\" fwhm_nm=\"" + shortest_number(f.fwhm_nm) +
         "\">" + spectrum_xml("transmission", f.transmission) + "</filter>\n";
  if (const auto& p = c.projector) {
    x += "  <projector width=\"" + std::to_string(p->width) + "\" height=\"" + std::to_string(p->height) + "\" focal_px=\"" +
         shortest_number(p->focal_px) + "\" cx=\"" + shortest_number(p->cx) + "\" cy=\"" + shortest_number(p->cy) + "\" black_level=\"" +
         shortest_number(p->black_level) + "\" ambient=\"" + shortest_number(p->ambient) + "\" patterns=\"" + xml_escape(p->patterns) + "\">" + pose_xml(p->pose);
    for (const Pose& position : p->positions) x += "<position>" + pose_xml(position) + "</position>";
    x += "</projector>\n";
  }
  for (const CaptureStandard& s : c.standards)
    x += "  <standard id=\"" + xml_escape(s.id) + "\" x_mm=\"" + shortest_number(s.x_mm) + "\" y_mm=\"" + shortest_number(s.y_mm) +
         "\" size_mm=\"" + shortest_number(s.size_mm) + "\">" + spectrum_xml("reflectance", s.reflectance) + "</standard>\n";
  if (!c.markers.empty()) {
    x += "  <markers dictionary=\"" + xml_escape(c.marker_dictionary) + "\">\n";
    for (const CaptureMarker& m : c.markers)
      x += "    <marker id=\"" + std::to_string(m.id) + "\" x_mm=\"" + shortest_number(m.x_mm) + "\" y_mm=\"" + shortest_number(m.y_mm) + "\" size_mm=\"" +
           shortest_number(m.size_mm) + "\"/>\n";
    x += "  </markers>\n";
  }
  for (const CaptureFrame& f : c.frames)
    x += "  <frame file=\"" + xml_escape(f.file) + "\" subimage=\"" + std::to_string(f.subimage) + "\" camera=\"" + xml_escape(f.camera) +
         "\" step=\"" + std::to_string(f.step) + "\" light=\"" + xml_escape(f.light) + "\" filter=\"" + xml_escape(f.filter) +
         "\" exposure_s=\"" + shortest_number(f.exposure_s) + "\" pattern=\"" + std::to_string(f.pattern) + (f.dark ? "\" dark=\"true" : "") +
         (f.projector_position ? "\" projector_position=\"" + std::to_string(f.projector_position) : "") +
         "\"/>\n";
  return x + "</capture>\n";
}

Capture parse_capture_manifest(const std::string& text, const std::string& source) {
  const XmlNode root = parse_xml(text, source);
  if (root.name != "capture") throw InputError(source + ": root element is <" + root.name + ">, expected <capture>");
  Checker check(source);
  Capture c;
  if (const std::string* major = root.attribute("major"); !major || *major != std::to_string(kCaptureMajor))
    throw InputError(source + ": capture manifest version " + (major ? *major : std::string("(none)")) + " is not one this spax reads (1.x)");
  if (const std::string* d = root.attribute("device")) c.device = *d;
  if (root.attribute("holder_mm")) c.holder_mm = check.real(root, "holder_mm", "capture", 0, 1e4);
  if (const std::string* t = root.attribute("truth")) c.truth = *t;
  if (const std::string* f = root.attribute("frames")) c.frames_folder = *f;

  std::set<std::string> camera_ids, light_ids, filter_ids, standard_ids;
  for (const XmlNode* n : root.children_named("camera")) {
    CaptureCamera k;
    k.id = check.text(*n, "id", "camera");
    check.unique(*n, camera_ids, k.id, "camera");
    const std::string who = "camera '" + k.id + "'";
    k.width = static_cast<std::uint32_t>(check.real(*n, "width", who, 1, 65536));
    k.height = static_cast<std::uint32_t>(check.real(*n, "height", who, 1, 65536));
    k.focal_px = check.real(*n, "focal_px", who, 0, 1e7, true);
    k.cx = check.real(*n, "cx", who, -1e6, 1e6);
    k.cy = check.real(*n, "cy", who, -1e6, 1e6);
    k.k1 = check.real(*n, "k1", who, -10, 10);
    k.k2 = check.real(*n, "k2", who, -10, 10);
    k.pixel_um = check.real(*n, "pixel_um", who, 0, 1000, true);
    if (n->attribute("vignetting")) k.vignetting = check.real(*n, "vignetting", who, 0, 1);
    if (n->attribute("white_e_per_s")) k.white_e_per_s = check.real(*n, "white_e_per_s", who, 0, 1e15, true);
    k.pose = check.pose(*n, who);
    if (const XmlNode* s = n->child("sensor")) {
      // Gain and read noise go together; both absent means "estimate them from the frames".
      const bool noise_given = s->attribute("gain_e_per_dn") || s->attribute("read_noise_e");
      k.sensor.gain = noise_given ? check.real(*s, "gain_e_per_dn", who, 0, 1e6, true) : NAN;
      k.sensor.read_noise = noise_given ? check.real(*s, "read_noise_e", who, 0, 1e6) : NAN;
      k.sensor.dark_current = check.real(*s, "dark_current_e_per_s", who, 0, 1e9);
      k.sensor.adc_bits = static_cast<int>(check.real(*s, "adc_bits", who, 8, 16));
      k.sensor.black_level = check.real(*s, "black_level_dn", who, 0, 65535);
      k.sensor.full_well = check.real(*s, "full_well_e", who, 0, 1e9, true);
      try {
        k.sensor.validate(who.c_str(), !noise_given);
      } catch (const InputError& e) {
        if ((!noise_given || std::isfinite(k.sensor.gain)) && std::isfinite(k.sensor.black_level)) check.problem(*s, e.what());
      }
    } else {
      check.problem(*n, who + ": missing <sensor>");
    }
    k.qe = check.spectrum(*n, "qe", who, 0, 1);
    c.cameras.push_back(std::move(k));
  }
  if (c.cameras.empty()) check.problem(root, "no <camera>");

  if (const XmlNode* t = root.child("turntable")) {
    c.turntable_deg = check.list(*t, "angles_deg", "turntable");
    if (c.turntable_deg.empty()) check.problem(*t, "turntable: no angles");
    if (t->attribute("axis_point_mm") || t->attribute("axis_direction")) {
      const std::vector<double> p = check.list(*t, "axis_point_mm", "turntable", 3), d = check.list(*t, "axis_direction", "turntable", 3);
      if (p.size() == 3) c.turntable_axis.point = Eigen::Vector3d(p[0], p[1], p[2]);
      if (d.size() == 3) {
        c.turntable_axis.direction = Eigen::Vector3d(d[0], d[1], d[2]);
        if (std::abs(c.turntable_axis.direction.norm() - 1) > 1e-6) check.problem(*t, "turntable: axis_direction is not a unit vector");
      }
    }
  } else {
    check.problem(root, "no <turntable>");
  }
  for (const XmlNode* n : root.children_named("light")) {
    CaptureLight l;
    l.id = check.text(*n, "id", "light");
    check.unique(*n, light_ids, l.id, "light");
    const std::string who = "light '" + l.id + "'";
    l.kind = check.text(*n, "kind", who);
    if (l.kind != "white" && l.kind != "colour") check.problem(*n, who + ": kind must be white or colour, not '" + l.kind + "'");
    const std::vector<double> p = check.list(*n, "position_mm", who, 3);
    if (p.size() == 3) l.position = Eigen::Vector3d(p[0], p[1], p[2]);
    l.intensity = check.real(*n, "intensity", who, 0, 1e12, true);
    l.spd = check.spectrum(*n, "spd", who, 0, 1e12);
    c.lights.push_back(std::move(l));
  }
  for (const XmlNode* n : root.children_named("filter")) {
    CaptureFilter f;
    f.id = check.text(*n, "id", "filter");
    check.unique(*n, filter_ids, f.id, "filter");
    const std::string who = "filter '" + f.id + "'";
    f.centre_nm = check.real(*n, "centre_nm", who, 200, 2000);
    f.fwhm_nm = check.real(*n, "fwhm_nm", who, 0, 1000, true);
    f.transmission = check.spectrum(*n, "transmission", who, 0, 1);
    c.filters.push_back(std::move(f));
  }
  if (const XmlNode* n = root.child("projector")) {
    CaptureProjector p;
    p.width = static_cast<std::uint32_t>(check.real(*n, "width", "projector", 1, 65536));
    p.height = static_cast<std::uint32_t>(check.real(*n, "height", "projector", 1, 65536));
    p.focal_px = check.real(*n, "focal_px", "projector", 0, 1e7, true);
    p.cx = check.real(*n, "cx", "projector", -1e6, 1e6);
    p.cy = check.real(*n, "cy", "projector", -1e6, 1e6);
    p.black_level = check.real(*n, "black_level", "projector", 0, 1);
    if (n->attribute("ambient")) p.ambient = check.real(*n, "ambient", "projector", 0, 1);
    p.patterns = check.text(*n, "patterns", "projector");
    if (p.patterns != "gray-code") check.problem(*n, "projector: patterns '" + p.patterns + "' unknown (gray-code)");
    p.pose = check.pose(*n, "projector");
    for (const XmlNode* position : n->children_named("position")) p.positions.push_back(check.pose(*position, "projector position"));
    c.projector = p;
  }
  for (const XmlNode* n : root.children_named("standard")) {
    CaptureStandard s;
    s.id = check.text(*n, "id", "standard");
    check.unique(*n, standard_ids, s.id, "standard");
    const std::string who = "standard '" + s.id + "'";
    s.x_mm = check.real(*n, "x_mm", who, -1e4, 1e4);
    s.y_mm = check.real(*n, "y_mm", who, -1e4, 1e4);
    s.size_mm = check.real(*n, "size_mm", who, 0, 1e4, true);
    s.reflectance = check.spectrum(*n, "reflectance", who, 0, 1);
    c.standards.push_back(std::move(s));
  }
  if (const XmlNode* n = root.child("markers")) {
    c.marker_dictionary = check.text(*n, "dictionary", "markers");
    for (const XmlNode* m : n->children_named("marker")) {
      CaptureMarker marker;
      const double id = check.real(*m, "id", "marker", 0, 1e6);
      marker.id = std::isfinite(id) ? static_cast<int>(id) : 0;
      const std::string who = "marker " + std::to_string(marker.id);
      marker.x_mm = check.real(*m, "x_mm", who, -1e4, 1e4);
      marker.y_mm = check.real(*m, "y_mm", who, -1e4, 1e4);
      marker.size_mm = check.real(*m, "size_mm", who, 0, 1e4, true);
      c.markers.push_back(marker);
    }
    if (c.markers.empty()) check.problem(*n, "markers: no <marker>");
    else if (!c.marker_dictionary.empty())
      for (const std::string& problem : marker_layout_problems(c)) check.problem(*n, problem);
  }
  const std::size_t patterns =
      c.projector && c.projector->width > 0 && c.projector->height > 0 ? GrayCodePatterns(c.projector->width, c.projector->height).count() : 0;
  for (const XmlNode* n : root.children_named("frame")) {
    CaptureFrame f;
    f.file = check.text(*n, "file", "frame");
    const std::string who = "frame " + f.file + (n->attribute("subimage") ? "#" + *n->attribute("subimage") : "");
    if (f.file.empty() || f.file.find("..") != std::string::npos || f.file.front() == '/')
      check.problem(*n, who + ": file must be a name inside the capture folder");
    f.subimage = static_cast<std::uint32_t>(check.real(*n, "subimage", who, 0, 1e6));
    f.camera = check.text(*n, "camera", who);
    if (!camera_ids.count(f.camera)) check.problem(*n, who + ": unknown camera '" + f.camera + "'");
    f.light = check.text(*n, "light", who);
    if (!f.light.empty() && !light_ids.count(f.light)) check.problem(*n, who + ": unknown light '" + f.light + "'");
    if (const std::string* filter = n->attribute("filter")) f.filter = *filter;
    if (!f.filter.empty() && !filter_ids.count(f.filter)) check.problem(*n, who + ": unknown filter '" + f.filter + "'");
    const double step = check.real(*n, "step", who, 0, 1e6);
    if (std::isfinite(step) && step >= static_cast<double>(c.turntable_deg.size()) && !c.turntable_deg.empty())
      check.problem(*n, who + ": turntable step " + shortest_number(step) + " but only " + std::to_string(c.turntable_deg.size()) + " angles");
    f.step = std::isfinite(step) ? static_cast<std::uint32_t>(step) : 0;
    f.exposure_s = check.real(*n, "exposure_s", who, 0, 3600, true);
    const double pattern = check.real(*n, "pattern", who, -1, 1e6);
    f.pattern = std::isfinite(pattern) ? static_cast<int>(pattern) : -1;
    if (f.pattern >= 0 && static_cast<std::size_t>(f.pattern) >= patterns)
      check.problem(*n, who + ": pattern " + std::to_string(f.pattern) + (patterns ? " beyond the projector's " + std::to_string(patterns) : " but the capture has no projector"));
    if (n->attribute("projector_position")) {
      const double k = check.real(*n, "projector_position", who, 0, 1e6);
      f.projector_position = std::isfinite(k) ? static_cast<std::uint32_t>(k) : 0;
      if (f.projector_position > (c.projector ? c.projector->positions.size() : 0))
        check.problem(*n, who + ": projector position " + std::to_string(f.projector_position) + " but the projector has " +
                              std::to_string(c.projector ? c.projector->positions.size() + 1 : 0));
    }
    if (const std::string* dark = n->attribute("dark")) {
      if (*dark != "true" && *dark != "false") check.problem(*n, who + ": dark=\"" + *dark + "\"; use true or false");
      f.dark = *dark == "true";
    }
    if (f.dark && (!f.light.empty() || f.pattern >= 0)) check.problem(*n, who + ": a dark frame has neither a light nor a pattern");
    if (!f.dark && f.light.empty() && f.pattern < 0) check.problem(*n, who + ": neither a light nor a projector pattern (dark=\"true\" for a dark frame)");
    c.frames.push_back(std::move(f));
  }
  if (c.frames.empty()) check.problem(root, "no <frame>");
  check.finish();
  return c;
}

void write_capture_manifest(const std::filesystem::path& path, const Capture& capture) {
  write_file_atomically(path, capture_manifest_xml(capture));
}

std::filesystem::path manifest_path(const std::filesystem::path& capture) {
  // A folder, or anything not named .xml (a missing folder is then reported by its manifest).
  const bool file = !std::filesystem::is_directory(capture) && capture.extension() == ".xml";
  return file ? capture : capture / "manifest.xml";
}

std::filesystem::path frames_folder(const std::filesystem::path& manifest, const Capture& capture) {
  return capture.frames_folder.empty() ? manifest.parent_path() : manifest.parent_path() / capture.frames_folder;
}

Capture read_capture_manifest(const std::filesystem::path& path) {
  return parse_capture_manifest(detail::read_text_file(path, 256 << 20), path.string());
}

}  // namespace spax
