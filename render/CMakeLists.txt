add_library(spax_render ward.cpp blinn_phong.cpp representation.cpp lambert_lobe_maps.cpp svbrdf_ward.cpp dichromatic.cpp heightfield.cpp scene.cpp
  renderer.cpp texel_footprint.cpp svbrdf_resample.cpp pixel_samples.cpp ward_ggx_fit.cpp nearest_svbrdf.cpp btf_dfmf.cpp btf_sampling.cpp btf_representation.cpp builtin_materials.cpp false_colour.cpp audit.cpp gray_code.cpp tac7.cpp virtual_scanner.cpp capture_geometry.cpp holder_markers.cpp device_tolerance.cpp)
target_link_libraries(spax_render PUBLIC spax_spectral)
# OpenCV's aruco module (contrib; Debian has no CMake config for it) gives the holder markers'
# bitmaps, so the virtual scanner paints exactly the codes the calibration detects.
find_path(OPENCV_ARUCO_INCLUDE opencv2/aruco.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_ARUCO_LIBRARY opencv_aruco REQUIRED)
target_include_directories(spax_render SYSTEM PRIVATE ${OPENCV_ARUCO_INCLUDE})
target_link_libraries(spax_render PRIVATE ${OPENCV_ARUCO_LIBRARY} ${OPENCV_CORE_LIBRARY})
