# Inverse problems on captures: calibration, structured-light geometry, the sample store and photometric stereo (the SVBRDF fit follows).
add_library(spax_fit frames/capture_calibration.cpp geometry/delaunay.cpp geometry/gray_code_decode.cpp geometry/triangulation.cpp geometry/height_from_points.cpp geometry/geometry_pipeline.cpp geometry/height_comparison.cpp geometry/cloud_comparison.cpp geometry/point_grid.cpp geometry/point_normals.cpp geometry/poisson_mesh.cpp geometry/support_plane.cpp samples/sample_store.cpp samples/object_sample_store.cpp frames/frame_spill.cpp svbrdf/photometric_stereo.cpp svbrdf/texel_clustering.cpp dichromatic/dichromatic_fit.cpp svbrdf/ward_texel_fit.cpp svbrdf/synthetic_texels.cpp svbrdf/svbrdf_fit.cpp svbrdf/svbrdf_material.cpp svbrdf/spatial_outliers.cpp svbrdf/texel_maps.cpp dichromatic/dichromatic_material.cpp light_dome/single_view.cpp light_dome/sphere_in_image.cpp light_dome/light_calibration.cpp light_dome/sphere_silhouette.cpp measured/brdf_fit.cpp measured/brdf_material.cpp scan/scan_pipeline.cpp scan/object_geometry.cpp scan/object_scan.cpp scan/object_comparison.cpp share/rank_share.cpp scan/svbrdf_comparison.cpp btf/blas_gemm.cpp btf/randomized_svd.cpp btf/dfmf_compress.cpp btf/btf_resample.cpp btf/btf_hole_fill.cpp btf/btf_scan.cpp btf/synthetic_btf_capture.cpp calibration/marker_detection.cpp calibration/adjustment_terms.cpp calibration/device_calibration.cpp calibration/structured_light_adjustment.cpp calibration/turntable_alignment.cpp atlas/mesh_charts.cpp atlas/chart_flattening.cpp atlas/chart_packing.cpp atlas/texture_atlas.cpp)
# The streamed SVD's products (fit/btf/blas_gemm.hpp): kernels picked at run time for the CPU.
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
# OpenCV (core, imgproc; Debian has no CMake config for the contrib build) finds a sphere's
# silhouette by its Hough transform (fit/light_dome/sphere_silhouette.cpp).
find_path(OPENCV_IMGPROC_INCLUDE opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
target_include_directories(spax_fit SYSTEM PRIVATE ${OPENCV_IMGPROC_INCLUDE})
# OpenCV's aruco finds the holder's markers and calib3d's PnP gives each camera a first pose
# (fit/calibration/marker_detection, fit/calibration/device_calibration); Ceres adjusts the whole device's geometry.
find_library(OPENCV_ARUCO_LIBRARY opencv_aruco REQUIRED)
find_library(OPENCV_CALIB3D_LIBRARY opencv_calib3d REQUIRED)
find_library(OPENCV_VIDEO_LIBRARY opencv_video REQUIRED)
find_package(Ceres REQUIRED)
target_link_libraries(spax_fit PUBLIC spax_render spax_spectral PRIVATE PkgConfig::OPENBLAS ${OPENCV_ARUCO_LIBRARY} ${OPENCV_CALIB3D_LIBRARY} ${OPENCV_VIDEO_LIBRARY} ${OPENCV_IMGPROC_LIBRARY} ${OPENCV_CORE_LIBRARY} Ceres::ceres)
target_link_libraries(spax_fit PRIVATE ${CMAKE_DL_LIBS})

# Open3D's screened Poisson reconstruction of a whole object's mesh, in a plugin opened on first
# use (geometry/poisson_plugin.h): linking Open3D's ~100 libraries would cost every spax command
# 70 ms to start. Built into lib/spax/, as installed.
find_path(OPEN3D_INCLUDE open3d/Open3D.h REQUIRED)
find_library(OPEN3D_LIBRARY Open3D REQUIRED)
find_library(FMT_LIBRARY fmt REQUIRED)
add_library(spax_poisson MODULE geometry/poisson_plugin.cpp)
target_include_directories(spax_poisson PRIVATE ${CMAKE_SOURCE_DIR})
target_include_directories(spax_poisson SYSTEM PRIVATE ${OPEN3D_INCLUDE})
target_link_libraries(spax_poisson PRIVATE ${OPEN3D_LIBRARY} ${FMT_LIBRARY} Eigen3::Eigen)
set_target_properties(spax_poisson PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/spax PREFIX lib)
