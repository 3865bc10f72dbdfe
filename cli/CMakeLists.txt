# The commands, as a static library: bin/spax is main.cpp over it, and the Python module (python/)
# calls the same option parsing and command code, so both take the same options and give the
# same messages.
add_library(spax_cli STATIC photos/bracket_merge.cpp photos/light_images.cpp photos/lights_command.cpp scan/scan_command.cpp scan/scan_report.cpp scan/calibrate_command.cpp scan/calibration_report.cpp scan/fit_checkpoint.cpp demo/demo_command.cpp demo/demo_appearance.cpp demo/demo_btf.cpp demo/demo_object.cpp demo/demo_goals.cpp demo_page.cpp photos/fit_images_command.cpp measured/fit_brdf_command.cpp measured/fit_brdf_page.cpp export_command.cpp view_command.cpp ranks.cpp args.cpp number_arguments.cpp spectrum_source.cpp material_source.cpp object_source.cpp
  display_output.cpp audit_report.cpp color_command.cpp render_command.cpp audit_command.cpp file_commands.cpp capture/patterns_command.cpp capture/capture_commands.cpp capture/simulate_command.cpp photos/hdr_command.cpp color_calibrate_command.cpp scan/geometry_command.cpp)
target_link_libraries(spax_cli PUBLIC spax_formats spax_fit spax_render spax_spectral PRIVATE ${CMAKE_DL_LIBS})

add_executable(spax main.cpp)
target_link_libraries(spax PRIVATE spax_cli)
add_dependencies(spax spax_photo spax_poisson spax_share)  # photographs other than PNG and objects' meshes go through plugins; spax view copies three.js

# Open MPI in a plugin (mpi_plugin.h), opened only under mpirun: linking it would slow every
# command's start. Without it spax is complete; mpirun -n N spax scan then says so.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND NOT SPAX_SANITIZE)
  set(spax_mpi_default ON)
else()
  set(spax_mpi_default OFF)
endif()
option(SPAX_WITH_MPI "Build libspax_mpi.so, with which mpirun -n N spax scan shares a scan's tiles over ranks" ${spax_mpi_default})
if(SPAX_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(spax_mpi MODULE mpi_plugin.cpp)
  target_include_directories(spax_mpi PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(spax_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(spax_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/spax PREFIX lib)
  add_dependencies(spax spax_mpi)
endif()

# share/spax/: three.js r160 (npm, package.json) and its licence, copied into every spax view page.
set(spax_three ${PROJECT_SOURCE_DIR}/node_modules/three)
set(spax_share ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/spax)
add_custom_command(OUTPUT ${spax_share}/three.min.js ${spax_share}/three.LICENSE
  COMMAND ${CMAKE_COMMAND} -E copy ${spax_three}/build/three.min.js ${spax_share}/three.min.js
  COMMAND ${CMAKE_COMMAND} -E copy ${spax_three}/LICENSE ${spax_share}/three.LICENSE
  DEPENDS ${spax_three}/build/three.min.js ${spax_three}/LICENSE
  COMMENT "share/spax: three.js from node_modules (scripts/setup runs npm ci first)")
add_custom_target(spax_share ALL DEPENDS ${spax_share}/three.min.js ${spax_share}/three.LICENSE)
