// Materials for Python: read and write .spax files, and every map as a numpy array that views the
// material's own memory (no copy; writing into a writable map changes the material, and
// write() saves it). Derived data (the heightfield's normals, a BTF's factors) are read-only.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>

#include "cli/material_source.hpp"
#include "formats/material/spax_material.hpp"
#include "python/bindings.hpp"
#include "python/command_argv.hpp"
#include "render/material/btf_representation.hpp"
#include "render/material/dichromatic.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/error.hpp"

namespace py = pybind11;

namespace spax::python {
namespace {

using MaterialPtr = std::shared_ptr<Material>;

// A view of `count` values of T at data, shaped, kept alive by owner (the Python Material).
template <typename T>
py::array view(py::handle owner, const T* data, std::vector<py::ssize_t> shape, bool writable) {
  py::array_t<T> a(shape, const_cast<T*>(data), owner);
  if (!writable) a.attr("flags").attr("writeable") = false;
  return a;
}

std::vector<py::ssize_t> texels(const Representation& r, std::size_t per_texel = 1) {
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(r.height()), static_cast<py::ssize_t>(r.width())};
  if (per_texel > 1) shape.push_back(static_cast<py::ssize_t>(per_texel));
  return shape;
}

// The maps of the primary representation by the names docs/format.md gives them.
py::dict maps(py::object self) {
  Material& m = *self.cast<MaterialPtr>();
  py::dict d;
  if (m.representations.empty()) return d;
  // The representation was made non-const (readers, fits); the material shares it as const.
  auto& r = const_cast<Representation&>(m.primary());
  if (auto* lobes = dynamic_cast<LambertLobeMaps*>(&r)) {
    d["kd"] = view(self, lobes->kd.data(), texels(r, r.grid().count), true);
    d["ks"] = view(self, lobes->ks.data(), texels(r, r.grid().count), true);
    d["normal"] = view(self, lobes->normal.data()->data(), texels(r, 3), true);
  }
  if (auto* s = dynamic_cast<SvbrdfWard*>(&r)) {
    d["alpha_x"] = view(self, s->alpha_x.data(), texels(r), true);
    d["alpha_y"] = view(self, s->alpha_y.data(), texels(r), true);
    d["phi"] = view(self, s->phi.data(), texels(r), true);
    if (s->fresnel()) d["f0"] = view(self, s->f0.data(), texels(r), true);
  }
  if (auto* b = dynamic_cast<DichromaticBlinnPhong*>(&r)) d["exponent"] = view(self, b->exponent.data(), texels(r), true);
  if (auto* btf = dynamic_cast<BtfDfmfRepresentation*>(&r)) {
    const DfmfBtf& f = btf->btf();
    for (std::size_t c = 0; c < f.channels.size(); ++c) {
      const DfmfChannel& ch = f.channels[c];
      const std::string name = f.channel_names[c];
      // Eigen is column-major: a (rows × k) matrix is k columns of rows values.
      d[py::str("U_" + name)] = view(self, ch.U.data(), {ch.U.cols(), ch.U.rows()}, false);
      d[py::str("SxV_" + name)] = view(self, ch.SxV.data(), {ch.SxV.cols(), ch.SxV.rows()}, false);
    }
    d["spectral_basis"] = view(self, btf->spectral_basis().data(), {btf->spectral_basis().cols(), btf->spectral_basis().rows()}, false);
  }
  return d;
}

}  // namespace

void bind_material(py::module_& m) {
  py::class_<Material, MaterialPtr>(m, "Material", "A measured or built-in material: heightfield, representations, regions, metadata")
      .def_readwrite("name", &Material::name)
      .def_property_readonly("representation", [](const Material& x) { return x.representations.empty() ? std::string() : x.primary().type(); },
                             "the primary representation's type: svbrdf-ward, dichromatic-blinn-phong or btf-dfmf")
      .def_property_readonly("representations", [](const Material& x) {
        std::vector<std::string> t;
        for (const auto& r : x.representations) t.push_back(r->type());
        return t;
      })
      .def_property_readonly("width", [](const Material& x) { return x.heightfield.width(); })
      .def_property_readonly("height", [](const Material& x) { return x.heightfield.height(); })
      .def_property_readonly("pitch_mm", [](const Material& x) { return x.heightfield.pitch(); })
      .def_property_readonly("wavelengths", [](const Material& x) {
        const WavelengthGrid& g = x.primary().grid();
        py::array_t<double> w(g.count);
        for (std::size_t i = 0; i < g.count; ++i) w.mutable_data()[i] = g[i];
        return w;
      }, "nm, the primary representation's grid (kd and ks have one value per wavelength)")
      .def_property_readonly("heights", [](py::object self) {
        const Heightfield& h = self.cast<MaterialPtr>()->heightfield;
        return view(self, h.heights().data(), {static_cast<py::ssize_t>(h.height()), static_cast<py::ssize_t>(h.width())}, false);
      }, "height in mm per sample (read-only: set_heights replaces the heightfield)")
      .def("set_heights", [](Material& x, py::array_t<float, py::array::c_style | py::array::forcecast> heights, double pitch_mm) {
        if (heights.ndim() != 2 || heights.shape(0) != static_cast<py::ssize_t>(x.heightfield.height()) || heights.shape(1) != static_cast<py::ssize_t>(x.heightfield.width()))
          throw InputError("set_heights: expected an array of the material's shape (height, width)");
        x.heightfield = Heightfield(x.heightfield.width(), x.heightfield.height(), pitch_mm, std::vector<float>(heights.data(), heights.data() + heights.size()));
      }, py::arg("heights"), py::arg("pitch_mm"))
      .def_property_readonly("maps", &maps, "the primary representation's maps as numpy views (texel rows × columns [× values])")
      .def_property_readonly("regions", [](py::object self) {
        Material& x = *self.cast<MaterialPtr>();
        if (x.regions.size() != x.heightfield.width() * x.heightfield.height()) return py::object(py::none());
        return py::object(view(self, x.regions.data(), {static_cast<py::ssize_t>(x.heightfield.height()), static_cast<py::ssize_t>(x.heightfield.width())}, true));
      }, "region index per texel (into region_names), or None when the material has no regions")
      .def_readwrite("region_names", &Material::region_names)
      .def_readwrite("metadata", &Material::metadata)
      .def_property_readonly("auxiliary", [](py::object self) {
        Material& x = *self.cast<MaterialPtr>();
        py::dict d;
        for (AuxiliaryMap& a : x.auxiliary)
          if (a.values.size() == x.heightfield.width() * x.heightfield.height()) d[py::str(a.name)] = view(self, a.values.data(), {static_cast<py::ssize_t>(x.heightfield.height()), static_cast<py::ssize_t>(x.heightfield.width())}, true);
        return d;
      }, "per-texel maps that travel with the material (a fit's residual, iterations, flags)")
      .def("__repr__", [](const Material& x) {
        return "<spax.Material '" + x.name + "' " + std::to_string(x.heightfield.width()) + "x" + std::to_string(x.heightfield.height()) + " " +
               (x.representations.empty() ? std::string("(empty)") : x.primary().type()) + ">";
      });

  m.def("read", [](const std::filesystem::path& path) {
          py::gil_scoped_release release;
          return std::make_shared<Material>(read_spax(path));
        }, py::arg("path"), "a .spax file, validated (InputError naming the file and the problem)");
  m.def("write", [](const Material& material, const std::filesystem::path& path, bool half, int level) {
          if (level < 1 || level > 19) throw InputError("write: level " + std::to_string(level) + ": give 1 to 19");
          py::gil_scoped_release release;
          write_spax(path, material, SpaxWriteOptions{level, half, 256});
        }, py::arg("material"), py::arg("path"), py::arg("half") = false, py::arg("level") = 9,
        "atomic and deterministic; half stores appearance maps as f16");
  m.def("load_material", [](const std::string& argument, const std::vector<std::string>& options) {
          const cli::Args args = command_args("material", {argument}, options, cli::material_options());
          py::gil_scoped_release release;
          return std::make_shared<Material>(cli::load_material(argument, args));
        }, py::arg("argument"), py::arg("options"),
        "a MATERIAL argument as the commands take it: a .spax file, a folder of EXR maps, builtin:tile, builtin:chart");
}

}  // namespace spax::python
