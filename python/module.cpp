// import spax: the compiled part (spax/_spax.*.so); spax/__init__.py adds the keyword-argument
// front ends. Every InputError becomes spax.InputError (a ValueError) with the message the
// command line prints after "spax: error: ".
#include <pybind11/pybind11.h>

#include "python/bindings.hpp"
#include "spax/version.hpp"
#include "spectral/error.hpp"

PYBIND11_MODULE(_spax, m) {
  m.doc() = "spax: measured, multi-spectral material appearance (C++ core)";
  pybind11::register_exception<spax::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("__version__") = spax::version();
  m.attr("format_version") = pybind11::make_tuple(SPAX_FORMAT_VERSION_MAJOR, SPAX_FORMAT_VERSION_MINOR);
  spax::python::bind_colour(m);
  spax::python::bind_material(m);
  spax::python::bind_commands(m);
}
