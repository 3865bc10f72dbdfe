# Inverse problems on captures: calibration, structured-light geometry, the sample store and photometric stereo (the SVBRDF fit follows).
add_library(spax_fit capture_calibration.cpp delaunay.cpp gray_code_decode.cpp triangulation.cpp height_from_points.cpp geometry_pipeline.cpp height_comparison.cpp sample_store.cpp frame_spill.cpp photometric_stereo.cpp texel_clustering.cpp dichromatic_fit.cpp ward_texel_fit.cpp synthetic_texels.cpp svbrdf_fit.cpp svbrdf_material.cpp spatial_outliers.cpp texel_maps.cpp dichromatic_material.cpp single_view.cpp sphere_in_image.cpp light_calibration.cpp sphere_silhouette.cpp brdf_fit.cpp brdf_material.cpp scan_pipeline.cpp rank_share.cpp svbrdf_comparison.cpp blas_gemm.cpp randomized_svd.cpp dfmf_compress.cpp btf_resample.cpp btf_hole_fill.cpp btf_scan.cpp synthetic_btf_capture.cpp marker_detection.cpp device_calibration.cpp)
# The streamed SVD's products (fit/blas_gemm.hpp): kernels picked at run time for the CPU.
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
# OpenCV (core, imgproc; Debian has no CMake config for the contrib build) finds a sphere's
# silhouette by its Hough transform (fit/sphere_silhouette.cpp).
find_path(OPENCV_IMGPROC_INCLUDE opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
target_include_directories(spax_fit SYSTEM PRIVATE ${OPENCV_IMGPROC_INCLUDE})
# OpenCV's aruco finds the holder's markers and calib3d's PnP gives each camera a first pose
# (fit/marker_detection, fit/device_calibration); Ceres adjusts the whole device's geometry.
find_library(OPENCV_ARUCO_LIBRARY opencv_aruco REQUIRED)
find_library(OPENCV_CALIB3D_LIBRARY opencv_calib3d REQUIRED)
find_library(OPENCV_VIDEO_LIBRARY opencv_video REQUIRED)
find_package(Ceres REQUIRED)
target_link_libraries(spax_fit PUBLIC spax_render spax_spectral PRIVATE PkgConfig::OPENBLAS ${OPENCV_ARUCO_LIBRARY} ${OPENCV_CALIB3D_LIBRARY} ${OPENCV_VIDEO_LIBRARY} ${OPENCV_IMGPROC_LIBRARY} ${OPENCV_CORE_LIBRARY} Ceres::ceres)
