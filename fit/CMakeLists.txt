# The fit module has no sources yet (see docs/architecture.md); an interface target keeps the
# dependency graph of DESIGN.md in place so later code drops in without rewiring.
add_library(spax_fit INTERFACE)
target_link_libraries(spax_fit INTERFACE spax_render spax_spectral)
