// The commands for Python: render and audit return numpy images (and the audit's report as
// JSON text); any command runs in-process with a progress callback (scan, fit-images).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "cli/audit_report.hpp"
#include "cli/commands.hpp"
#include "cli/material_source.hpp"
#include "cli/object_source.hpp"
#include "cli/progress.hpp"
#include "python/bindings.hpp"
#include "python/command_argv.hpp"
#include "spectral/error.hpp"

namespace py = pybind11;

namespace spax::python {
namespace {

using MaterialPtr = std::shared_ptr<Material>;

// A float image of rows × columns × channels, handing its storage to numpy (no copy).
py::array_t<float> image_array(std::vector<float> values, std::size_t width, std::size_t height, std::size_t channels) {
  auto* owned = new std::vector<float>(std::move(values));
  py::capsule free_it(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width)};
  if (channels > 1) shape.push_back(static_cast<py::ssize_t>(channels));
  return py::array_t<float>(shape, owned->data(), free_it);
}

py::array_t<float> xyz_image(const RenderResult& r) {
  std::vector<float> v;
  v.reserve(r.xyz.size() * 3);
  for (const Eigen::Vector3f& p : r.xyz) v.insert(v.end(), {p.x(), p.y(), p.z()});
  return image_array(std::move(v), r.width, r.height, 3);
}

// A MATERIAL given as a spax.Material or as the commands' argument (a path, builtin:tile, ...).
std::shared_ptr<const Material> material_of(py::handle material, const cli::Args& args) {
  if (py::isinstance<py::str>(material)) return std::make_shared<const Material>(cli::load_material(material.cast<std::string>(), args));
  return material.cast<MaterialPtr>();
}
std::string material_name(py::handle material) { return py::isinstance<py::str>(material) ? material.cast<std::string>() : material.cast<MaterialPtr>()->name; }

// Runs f with the GIL released and the commands' progress sent to callback (None: nowhere). An
// exception the callback raises is re-raised when f returns (the command cannot be stopped midway).
template <typename F>
auto with_progress(py::object callback, F f) {
  std::optional<py::error_already_set> raised;
  if (!callback.is_none())
    cli::progress_listener() = [&](const std::string& label, double fraction) {
      py::gil_scoped_acquire gil;
      if (raised) return;
      try {
        callback(label, fraction);
      } catch (py::error_already_set& e) {
        raised = std::move(e);
      }
    };
  else
    cli::progress_listener() = [](const std::string&, double) {};  // quiet, as in a notebook
  struct Reset {
    ~Reset() { cli::progress_listener() = nullptr; }
  } reset;
  auto result = [&] {
    py::gil_scoped_release release;
    return f();
  }();
  if (raised) throw std::move(*raised);
  return result;
}

}  // namespace

void bind_commands(py::module_& m) {
  m.def("render", [](py::object material, const std::vector<std::string>& options, py::object progress) {
          const cli::Args args = command_args("render", {material_name(material)}, options, cli::render_option_specs());
          // A whole object (builtin:vase, a mesh file) by name, or a flat material.
          const bool object = py::isinstance<py::str>(material) && cli::is_object_argument(material_name(material));
          cli::RenderJob job = cli::parse_render_job(args, 1, object);
          std::optional<Object> obj;
          std::shared_ptr<const Material> mat;
          if (object) obj = cli::load_object(material_name(material), args);
          else mat = material_of(material, args);
          const RenderResult r = with_progress(progress, [&] {
            cli::Progress shown("rendering", true);  // to the listener with_progress sets
            job.options.progress = [&](double f) { shown.update(f); };
            return obj ? render(*obj, job.camera, job.lights, job.options) : render(*mat, job.camera, job.lights, job.options);
          });
          const bool alpha = job.options.samples_per_pixel > 1;
          ChannelImage c = cli::render_channels(r, alpha);
          return image_array(std::move(c.values), r.width, r.height, alpha ? 4 : 3);
        }, py::arg("material"), py::arg("options"), py::arg("progress") = py::none(),
        "XYZ (and A, the share of rays that hit, with spp > 1), exactly the EXR spax render writes");

  m.def("audit", [](py::object material, const std::vector<std::string>& options, py::object progress) {
          const cli::Args args = command_args("audit", {material_name(material)}, options, cli::audit_option_specs());
          cli::AuditJob job = cli::parse_audit_job(args);
          const auto mat = material_of(material, args);
          const std::string shown_as = material_name(material);  // as spax audit names it: the argument
          const bool chart = shown_as == "builtin:chart" && py::isinstance<py::str>(material);
          const cli::AuditReport report = with_progress(progress, [&] {
            cli::Progress shown("auditing", true);
            job.options.progress = [&](double f) { shown.update(f); };
            return cli::audit_report(*mat, shown_as, chart, job);
          });
          if (auto out = args.get("-o")) cli::write_audit_report(*out, report);
          py::dict images;
          for (const IlluminantAudit& a : report.illuminants) {
            py::dict d;
            d["spectral"] = xyz_image(a.spectral);
            d["rgb"] = xyz_image(a.rgb);
            d["delta_e"] = image_array(a.delta_e, a.spectral.width, a.spectral.height, 1);
            std::vector<float> valid(a.valid.begin(), a.valid.end());
            d["counted"] = image_array(std::move(valid), a.spectral.width, a.spectral.height, 1);
            images[py::str(a.name)] = d;
          }
          return py::make_tuple(cli::audit_json(report), images);
        }, py::arg("material"), py::arg("options"), py::arg("progress") = py::none(),
        "(audit.json's text, {illuminant: {spectral, rgb (XYZ images), delta_e, counted}})");

  m.def("run", [](const std::string& command, const std::vector<std::string>& argv, py::object progress) {
          static const std::map<std::string, int (*)(const std::vector<std::string>&)> commands = {
              {"scan", cli::run_scan}, {"fit-images", cli::run_fit_images}, {"fit-brdf", cli::run_fit_brdf}, {"simulate", cli::run_simulate}, {"view", cli::run_view},
              {"export", cli::run_export}, {"lights", cli::run_lights}, {"hdr", cli::run_hdr}, {"geometry", cli::run_geometry}};
          const auto it = commands.find(command);
          if (it == commands.end()) throw InputError("spax.run: '" + command + "' is not a command run from Python");
          std::vector<std::string> full = {"spax", command};
          full.insert(full.end(), argv.begin(), argv.end());
          return with_progress(progress, [&] { return it->second(full); });
        }, py::arg("command"), py::arg("argv"), py::arg("progress") = py::none(),
        "runs `spax COMMAND ARGV...` in this process; InputError as the command line's");
}

}  // namespace spax::python
