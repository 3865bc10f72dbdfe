// The Python module spax._spax, in parts: colour science, materials and their maps, and the
// commands (render, audit, scan, fit-images) with the command line's own option parsing.
#pragma once
#include <pybind11/pybind11.h>

namespace spax::python {

void bind_colour(pybind11::module_& m);
void bind_material(pybind11::module_& m);
void bind_commands(pybind11::module_& m);

}  // namespace spax::python
