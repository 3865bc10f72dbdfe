// Colour science for Python: spectra and illuminants, tristimulus integration, L*a*b*, the
// colour-difference formulas and chromatic adaptation, vectorised over numpy arrays of (..., 3).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <Eigen/Core>
#include <optional>

#include "cli/spectrum_source.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "python/bindings.hpp"
#include "spectral/chromatic_adaptation.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"
#include "spectral/reflectance_integration.hpp"
#include "spectral/wavelength_grid.hpp"

namespace py = pybind11;

namespace spax::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> to_array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// Rows of 3 from an array whose last axis is 3 (InputError otherwise), and the shape to give back.
struct Triples {
  const double* data;
  std::size_t count;
  std::vector<py::ssize_t> shape;
};
Triples triples(const Doubles& a, const char* what) {
  if (a.ndim() < 1 || a.shape(a.ndim() - 1) != 3)
    throw InputError(std::string(what) + ": expected an array whose last axis has 3 values, got shape (" +
                     [&] { std::string s; for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i)); return s; }() + ")");
  return {a.data(), static_cast<std::size_t>(a.size() / 3), std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim())};
}
Eigen::Vector3d row(const Triples& t, std::size_t i) { return {t.data[3 * i], t.data[3 * i + 1], t.data[3 * i + 2]}; }
Eigen::Vector3d vector3(const Doubles& a, const char* what) {
  const Triples t = triples(a, what);
  if (t.count != 1) throw InputError(std::string(what) + ": expected one XYZ triple");
  return row(t, 0);
}

// f applied to each triple of a (and of b, of the same shape, when given).
template <typename F>
py::array_t<double> map_triples(const Doubles& a, const char* what, F f) {
  const Triples t = triples(a, what);
  py::array_t<double> out(t.shape);
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < t.count; ++i) {
    const Eigen::Vector3d v = f(row(t, i));
    o[3 * i] = v.x(), o[3 * i + 1] = v.y(), o[3 * i + 2] = v.z();
  }
  return out;
}

template <typename F>
py::array_t<double> pairwise(const Doubles& a, const Doubles& b, F f) {
  const Triples ta = triples(a, "lab1"), tb = triples(b, "lab2");
  if (ta.shape != tb.shape) throw InputError("delta_e: lab1 and lab2 have different shapes (broadcast them first)");
  std::vector<py::ssize_t> shape(ta.shape.begin(), ta.shape.end() - 1);
  py::array_t<double> out(shape);
  double* o = out.mutable_data();
  py::gil_scoped_release release;
  for (std::size_t i = 0; i < ta.count; ++i) o[i] = f(row(ta, i), row(tb, i));
  return out;
}

std::vector<double> wavelength_list(const Doubles& wavelengths) {
  if (wavelengths.ndim() != 1 || wavelengths.size() < 2) throw InputError("wavelengths: expected a 1-D array of at least 2 values");
  std::vector<double> w(wavelengths.data(), wavelengths.data() + wavelengths.size());
  for (std::size_t i = 1; i < w.size(); ++i)
    if (!(w[i] > w[i - 1])) throw InputError("wavelengths must increase (at index " + std::to_string(i) + ")");
  return w;
}

py::tuple spectrum_tuple(const SampledSpectrum& s) { return py::make_tuple(s.name, to_array(s.wavelengths), to_array(s.values)); }

}  // namespace

void bind_colour(py::module_& m) {
  m.def("illuminant", [](const std::string& name) { return spectrum_tuple(cli::illuminant_from_argument(name)); }, py::arg("name"),
        "(name, wavelengths, values) of a CIE illuminant by name (D65, A, F1-F12, FL3.x, HP1-5, LED-*, "
        "D<cct>, ...) or of an SPD file");
  m.def("illuminant_names", &illuminant_names);
  m.def("read_spectra", [](const std::filesystem::path& path, bool emission) {
          const SpectralTable t = read_spectra(path, emission ? SpectraKind::Emission : SpectraKind::Reflectance);
          py::array_t<double> values({t.size(), t.wavelengths.size()});
          for (std::size_t i = 0; i < t.size(); ++i) std::copy(t.columns[i].begin(), t.columns[i].end(), values.mutable_data(i, 0));
          return py::make_tuple(t.names, to_array(t.wavelengths), values);
        }, py::arg("path"), py::arg("emission") = false);
  m.def("write_spectra", [](const std::filesystem::path& path, const std::vector<std::string>& names, const Doubles& wavelengths, const Doubles& values, bool emission) {
          if (values.ndim() != 2 || values.shape(0) != static_cast<py::ssize_t>(names.size()) || values.shape(1) != wavelengths.size())
            throw InputError(path.string() + ": values must be (len(names), len(wavelengths))");
          SpectralTable t{{wavelengths.data(), wavelengths.data() + wavelengths.size()}, names, {}};
          for (std::size_t i = 0; i < names.size(); ++i) t.columns.emplace_back(values.data(i, 0), values.data(i, 0) + values.shape(1));
          write_spectra(path, t, emission ? SpectraKind::Emission : SpectraKind::Reflectance);
        }, py::arg("path"), py::arg("names"), py::arg("wavelengths"), py::arg("values"), py::arg("emission") = false);

  // Reflectances (rows of values on wavelengths) → XYZ (Y = 100 for the perfect diffuser), the
  // white and the method, as spax color lab computes them.
  m.def("reflectance_xyz", [](const Doubles& wavelengths, const Doubles& values, const std::string& illuminant, const std::string& observer,
                              const std::string& method, const std::string& grid) {
          const std::vector<double> at = wavelength_list(wavelengths);
          if (values.ndim() != 2 || values.shape(1) != wavelengths.size()) throw InputError("reflectance values must be (count, len(wavelengths))");
          std::optional<WavelengthGrid> g;
          if (!grid.empty()) g = WavelengthGrid::parse(grid);
          const ReflectanceIntegration integration = reflectance_integration(Observer::by_name(observer), cli::illuminant_from_argument(illuminant), at, method, g);
          py::array_t<double> out({values.shape(0), py::ssize_t{3}});
          for (py::ssize_t i = 0; i < values.shape(0); ++i) {
            const Eigen::Vector3d xyz = integration.xyz(std::vector<double>(values.data(i, 0), values.data(i, 0) + values.shape(1)));
            for (int k = 0; k < 3; ++k) *out.mutable_data(i, k) = xyz[k];
          }
          return py::make_tuple(out, py::array_t<double>(3, integration.white.data()), integration.method);
        }, py::arg("wavelengths"), py::arg("values"), py::arg("illuminant"), py::arg("observer"), py::arg("method") = "auto", py::arg("grid") = "",
        "ASTM E308 weights at 10 or 20 nm data's own wavelengths (ASTM E2022), else CIE 015 sums on the grid (default 380:780:5)");

  m.def("xyz_to_lab", [](const Doubles& xyz, const Doubles& white) {
          const Eigen::Vector3d w = vector3(white, "white");
          return map_triples(xyz, "xyz", [&](const Eigen::Vector3d& v) { return xyz_to_lab(v, w); });
        }, py::arg("xyz"), py::arg("white"), "CIE 015:2004 §8.2.1 L*a*b* of XYZ relative to the white (any common scale)");
  m.def("lab_to_xyz", [](const Doubles& lab, const Doubles& white) {
          const Eigen::Vector3d w = vector3(white, "white");
          return map_triples(lab, "lab", [&](const Eigen::Vector3d& v) { return lab_to_xyz(v, w); });
        }, py::arg("lab"), py::arg("white"));

  m.def("delta_e_76", [](const Doubles& a, const Doubles& b) { return pairwise(a, b, [](const auto& x, const auto& y) { return delta_e_76(x, y); }); },
        py::arg("lab1"), py::arg("lab2"), "CIE 015:2004 §8.2.1: Euclidean distance in L*a*b*");
  m.def("delta_e_94", [](const Doubles& a, const Doubles& b, bool textiles) {
          const auto app = textiles ? Cie94Application::Textiles : Cie94Application::GraphicArts;
          return pairwise(a, b, [&](const auto& x, const auto& y) { return delta_e_94(x, y, app); });
        }, py::arg("reference"), py::arg("sample"), py::arg("textiles") = false, "CIE 116-1995 (graphic arts, or textiles: kL 2, K1 0.048, K2 0.014)");
  m.def("delta_e_cmc", [](const Doubles& a, const Doubles& b, double l, double c) {
          return pairwise(a, b, [&](const auto& x, const auto& y) { return delta_e_cmc(x, y, l, c); });
        }, py::arg("reference"), py::arg("sample"), py::arg("l") = 2.0, py::arg("c") = 1.0, "CMC l:c (Clarke, McDonald & Rigg 1984; ISO 105-J03)");
  m.def("delta_e_2000", [](const Doubles& a, const Doubles& b, double kL, double kC, double kH) {
          return pairwise(a, b, [&](const auto& x, const auto& y) { return delta_e_2000(x, y, kL, kC, kH); });
        }, py::arg("lab1"), py::arg("lab2"), py::arg("kL") = 1.0, py::arg("kC") = 1.0, py::arg("kH") = 1.0,
        "CIEDE2000 (CIE 142-2001) as in Sharma, Wu & Dalal, Color Res. Appl. 30 (2005)");
  m.def("validate_delta_e_formula", [](const std::string& f) { validate_delta_e_formula(f); });

  m.def("adaptation_matrix", [](const std::string& method, const Doubles& source_white, const Doubles& destination_white) {
          const Eigen::Matrix3d a = adaptation_matrix(adaptation_method_by_name(method), vector3(source_white, "source_white"), vector3(destination_white, "destination_white"));
          py::array_t<double> out({3, 3});
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) *out.mutable_data(r, c) = a(r, c);
          return out;
        }, py::arg("method"), py::arg("source_white"), py::arg("destination_white"),
        "M⁻¹ diag(M w_dst / M w_src) M for xyz-scaling, von-kries, bradford, cat02 or cat16");
  m.def("adaptation_methods", &adaptation_method_names);
}

}  // namespace spax::python
