add_library(spax_spectral
  wavelength_grid.cpp spectrum.cpp embedded_data.cpp ${CMAKE_BINARY_DIR}/generated/embedded_data.cpp
  observer.cpp illuminant.cpp colorimetry.cpp color_spaces.cpp rgb_space.cpp reflectance_rgb.cpp
  chromatic_adaptation.cpp delta_e.cpp cct.cpp upsampling.cpp linear_basis.cpp camera/sensor.cpp camera/hdr_merge.cpp camera/camera_response.cpp spectral_reconstruction.cpp camera/photon_transfer.cpp camera/colour_correction.cpp version.cpp astm_weights.cpp reflectance_integration.cpp)
# In the build tree, headers are included as "spectral/x.hpp" from the source root; installed,
# they are include/spax/spectral/x.hpp, and users include <spax/spectral/x.hpp> (docs/api.md).
target_include_directories(spax_spectral PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spax>)
target_link_libraries(spax_spectral PUBLIC Eigen3::Eigen)
# The merge kernel's branch-free loops need the compiler to evaluate both sides of a select
# (no floating-point traps or errno are used anywhere in spax).
set_source_files_properties(camera/hdr_merge.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
