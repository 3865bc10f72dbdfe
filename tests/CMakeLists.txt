include(Catch)
find_package(OpenEXR REQUIRED)  # a test writes EXR files as other writers name their channels
# OpenCV's structured_light is a baseline for one test, never a dependency of the library.
# Debian's libopencv-contrib-dev has no CMake config of its own (libopencv-dev does, with all
# of OpenCV): find the two libraries directly.
find_path(OPENCV_INCLUDE opencv2/structured_light/graycodepattern.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE opencv_core REQUIRED)
find_library(OPENCV_STRUCTURED_LIGHT opencv_structured_light REQUIRED)

add_executable(spax_tests
  main.cpp test_support.cpp spax_test_files.cpp virtual_scan.cpp
  spectrum_test.cpp observer_test.cpp illuminant_test.cpp color_spaces_test.cpp rgb_space_test.cpp
  chromatic_adaptation_test.cpp delta_e_test.cpp cct_test.cpp upsampling_test.cpp
  spectra_files_test.cpp spec2cie_test.cpp brdf_test.cpp heightfield_test.cpp renderer_test.cpp spax_format_test.cpp spectral_exr_test.cpp sensor_test.cpp gray_code_test.cpp capture_manifest_test.cpp frame_tiff_test.cpp tac7_test.cpp virtual_scanner_test.cpp hdr_merge_test.cpp camera_response_test.cpp spectral_reconstruction_test.cpp capture_calibration_test.cpp photon_transfer_test.cpp colour_correction_test.cpp delaunay_test.cpp geometry_test.cpp ply_test.cpp gdal_grid_test.cpp opencv_gray_code_test.cpp sample_store_test.cpp texel_clustering_test.cpp dichromatic_fit_test.cpp ward_texel_fit_test.cpp svbrdf_fit_test.cpp ward_ggx_fit_test.cpp nearest_svbrdf_test.cpp randomized_svd_test.cpp dfmf_test.cpp bonn_btf_test.cpp btf_backend_test.cpp light_calibration_test.cpp texture_filter_test.cpp spatial_outliers_test.cpp brdf_measurement_test.cpp astm_weights_test.cpp device_calibration_test.cpp object_render_test.cpp dome_test.cpp mesh_file_test.cpp texture_atlas_test.cpp structured_light_adjustment_test.cpp object_sample_store_test.cpp)
target_link_libraries(spax_tests PRIVATE spax_fit spax_formats spax_render spax_spectral OpenEXR::OpenEXR Catch2::Catch2 ${OPENCV_STRUCTURED_LIGHT} ${OPENCV_CORE})
target_include_directories(spax_tests SYSTEM PRIVATE ${OPENCV_INCLUDE})
target_compile_definitions(spax_tests PRIVATE SPAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
catch_discover_tests(spax_tests)

# The unit tests CI runs under ASan + UBSan (scripts/sanitize): the readers, parsers and
# numerical kernels of spectral, render and formats. Not fit, so the sanitizer build stays
# short (fit's own tests run there with scripts/sanitize --all). Built only when asked for.
set(sanitize_tests spectrum observer illuminant color_spaces rgb_space chromatic_adaptation delta_e cct upsampling spectra_files
  spec2cie spax_format spectral_exr capture_manifest frame_tiff ply bonn_btf sensor hdr_merge camera_response photon_transfer
  colour_correction spectral_reconstruction brdf heightfield gray_code ward_ggx_fit object_render mesh_file dome)
list(TRANSFORM sanitize_tests APPEND _test.cpp)
add_executable(spax_sanitize_tests EXCLUDE_FROM_ALL main.cpp test_support.cpp spax_test_files.cpp ${sanitize_tests})
target_link_libraries(spax_sanitize_tests PRIVATE spax_formats spax_render spax_spectral OpenEXR::OpenEXR Catch2::Catch2)
target_compile_definitions(spax_sanitize_tests PRIVATE SPAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# End-to-end tests of the command line: each script runs build/bin/spax and checks its output.
file(GLOB cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script IN LISTS cli_tests)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:spax>)
endforeach()

# docs/format.md against a reader written from it alone (Python), compared with spax's own reading.
add_executable(spax_map_dump format_spec/spax_map_dump.cpp)
target_link_libraries(spax_map_dump PRIVATE spax_formats)
add_test(NAME format.spec_reader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_spec/spec_reader_test.sh $<TARGET_FILE:spax> $<TARGET_FILE:spax_map_dump>)

# A process of its own: its peak resident memory is the BTF compression's alone.
add_executable(spax_btf_memory_check btf_memory_check.cpp)
target_link_libraries(spax_btf_memory_check PRIVATE spax_fit spax_render spax_spectral)
add_test(NAME btf.memory COMMAND spax_btf_memory_check)
add_executable(spax_bonn_read_memory_check bonn_read_memory_check.cpp)
target_link_libraries(spax_bonn_read_memory_check PRIVATE spax_formats spax_render spax_spectral)
add_test(NAME btf.bonn_read_memory COMMAND spax_bonn_read_memory_check)
set_tests_properties(btf.memory btf.bonn_read_memory PROPERTIES SKIP_RETURN_CODE 77)

# The Python module (python3-pytest): tests/python/, against the module in the build tree.
if(TARGET spax_python)
  add_test(NAME python.module COMMAND ${SPAX_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SPAX_PYTHON_DIR};SPAX=$<TARGET_FILE:spax>;PYTHONDONTWRITEBYTECODE=1")
endif()

# Installing: a moved `cmake --install` prefix used by examples/ through find_package(spax) and by
# Python; the Debian package unpacked into a scratch root.
add_test(NAME install.find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/find_package.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME install.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})

# The house's plan: layers, rooms, their READMEs (tests/layout/check_layers.py).
add_test(NAME layout.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layers.py)
