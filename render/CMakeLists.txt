# The render module has no sources yet (see docs/architecture.md); an interface target keeps the
# dependency graph of DESIGN.md in place so later code drops in without rewiring.
add_library(spax_render INTERFACE)
target_link_libraries(spax_render INTERFACE spax_spectral)
