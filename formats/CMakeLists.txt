# Images go through OpenEXR and libpng directly: Debian 12's OpenImageIO pulls in some 250
# libraries (ffmpeg, OpenCV, GStreamer, GDAL) whose start-up costs every spax command 0.35 s.
# OpenEXR's headers are not in spax's public ones, so users need none of these packages' -dev files.
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
find_package(LibXml2 REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(spax_formats atomic_file.cpp output_path.cpp text_lines.cpp numeric_csv.cpp spectra_csv.cpp cgats.cpp spectra_file.cpp
  image_output.cpp display_transform.cpp sha256.cpp xml_tree.cpp spax_container.cpp spax_material.cpp
  spectral_exr.cpp exr_maps.cpp capture_manifest.cpp frame_tiff.cpp image_input.cpp photo_input.cpp colour_matrix.cpp ply.cpp json.cpp grid_mesh.cpp export_maps.cpp xml_writer.cpp gltf_export.cpp mtlx_export.cpp mitsuba_export.cpp pbrt_export.cpp viewer_page.cpp viewer_data.cpp viewer_btf.cpp viewer_export.cpp bonn_btf.cpp bonn_btf_material.cpp install_layout.cpp astm_brdf.cpp merl_brdf.cpp rgl_brdf.cpp)
# Run-time files relative to the code that looks for them (formats/install_layout.cpp): the
# library in a shared build, the executable in a static one.
if(BUILD_SHARED_LIBS)
  set(spax_here ${CMAKE_INSTALL_LIBDIR})
else()
  set(spax_here ${CMAKE_INSTALL_BINDIR})
endif()
file(RELATIVE_PATH spax_data_from_here /${spax_here} /${CMAKE_INSTALL_DATADIR}/spax)
file(RELATIVE_PATH spax_plugins_from_here /${spax_here} /${CMAKE_INSTALL_LIBDIR}/spax)
set_source_files_properties(install_layout.cpp PROPERTIES COMPILE_DEFINITIONS "SPAX_DATA_FROM_HERE=\"${spax_data_from_here}\";SPAX_PLUGINS_FROM_HERE=\"${spax_plugins_from_here}\"")
target_link_libraries(spax_formats PUBLIC spax_spectral spax_render PRIVATE ${CMAKE_DL_LIBS} OpenEXR::OpenEXR PNG::PNG TIFF::TIFF PkgConfig::OCIO LibXml2::LibXml2 PkgConfig::ZSTD)

# OpenImageIO for every other photograph format, in a plugin opened on first use (photo_plugin.h):
# linking it would cost every spax command its start-up. Built into lib/spax/, as installed.
# pkg-config, not OpenImageIO's CMake config: Debian's names /usr/bin tools of another package.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_library(spax_photo MODULE photo_plugin.cpp)
target_include_directories(spax_photo PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(spax_photo PRIVATE PkgConfig::OIIO)
set_target_properties(spax_photo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/spax PREFIX lib)
