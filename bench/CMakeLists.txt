# HDF5 is a comparison baseline for `spax-bench format` only, never a dependency of the library.
enable_language(C)  # FindHDF5 test-compiles a C file
find_package(HDF5 REQUIRED COMPONENTS C)
add_executable(spax-bench main.cpp colorimetry_bench.cpp relight_bench.cpp rays_bench.cpp format_bench.cpp simulate_bench.cpp hdr_bench.cpp geometry_bench.cpp fit_bench.cpp btf_bench.cpp scan_bench.cpp calibrate_bench.cpp atlas_bench.cpp)
target_link_libraries(spax-bench PRIVATE spax_fit spax_formats spax_render spax_spectral HDF5::HDF5)
# OpenCV's structured_light is the decoding baseline of `spax-bench geometry` (as in tests/).
find_path(OPENCV_INCLUDE opencv2/structured_light/graycodepattern.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE opencv_core REQUIRED)
find_library(OPENCV_STRUCTURED_LIGHT opencv_structured_light REQUIRED)
target_include_directories(spax-bench SYSTEM PRIVATE ${OPENCV_INCLUDE})
target_link_libraries(spax-bench PRIVATE ${OPENCV_STRUCTURED_LIGHT} ${OPENCV_CORE})
# Ceres is the per-texel baseline of `spax-bench fit` (spax's own fit does not use it), and in
# `spax-bench calibrate` it is timed against OpenCV's calibrateCamera (calib3d).
find_package(Ceres REQUIRED)
target_link_libraries(spax-bench PRIVATE Ceres::ceres ${OPENCV_CALIB3D_LIBRARY})
