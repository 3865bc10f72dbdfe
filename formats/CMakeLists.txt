# Images go through OpenEXR and libpng directly: Debian 12's OpenImageIO pulls in some 250
# libraries (ffmpeg, OpenCV, GStreamer, GDAL) whose start-up costs every spax command 0.35 s.
# OpenEXR's headers are not in spax's public ones, so users need none of these packages' -dev files.
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(TIFF REQUIRED)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
find_package(LibXml2 REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(spax_formats base/atomic_file.cpp base/output_path.cpp base/text_lines.cpp base/numeric_csv.cpp spectra/spectra_csv.cpp spectra/cgats.cpp spectra/spectra_file.cpp
  images/image_output.cpp images/display_transform.cpp base/sha256.cpp base/xml_tree.cpp material/spax_container.cpp material/spax_material.cpp
  material/spectral_exr.cpp material/exr_maps.cpp capture/capture_manifest.cpp capture/frame_tiff.cpp images/image_input.cpp images/photo_input.cpp spectra/colour_matrix.cpp geometry/ply.cpp base/json.cpp geometry/grid_mesh.cpp geometry/mesh_file.cpp export/export_maps.cpp base/xml_writer.cpp export/gltf_export.cpp export/mtlx_export.cpp export/mitsuba_export.cpp export/pbrt_export.cpp viewer/viewer_page.cpp viewer/viewer_data.cpp viewer/viewer_btf.cpp viewer/viewer_export.cpp measured/bonn_btf.cpp measured/bonn_btf_material.cpp base/install_layout.cpp measured/astm_brdf.cpp measured/merl_brdf.cpp measured/rgl_brdf.cpp)
# Run-time files relative to the code that looks for them (formats/base/install_layout.cpp): the
# library in a shared build, the executable in a static one.
if(BUILD_SHARED_LIBS)
  set(spax_here ${CMAKE_INSTALL_LIBDIR})
else()
  set(spax_here ${CMAKE_INSTALL_BINDIR})
endif()
file(RELATIVE_PATH spax_data_from_here /${spax_here} /${CMAKE_INSTALL_DATADIR}/spax)
file(RELATIVE_PATH spax_plugins_from_here /${spax_here} /${CMAKE_INSTALL_LIBDIR}/spax)
set_source_files_properties(base/install_layout.cpp PROPERTIES COMPILE_DEFINITIONS "SPAX_DATA_FROM_HERE=\"${spax_data_from_here}\";SPAX_PLUGINS_FROM_HERE=\"${spax_plugins_from_here}\"")
# assimp reads meshes (PLY, OBJ, glTF/GLB, …): a well-kept importer, not a parser written here. A
# plain library (few dependencies: zlib, draco, minizip), so the exported targets name no imported one.
find_path(ASSIMP_INCLUDE assimp/Importer.hpp REQUIRED)
find_library(ASSIMP_LIBRARY assimp REQUIRED)
target_include_directories(spax_formats SYSTEM PRIVATE ${ASSIMP_INCLUDE})
target_link_libraries(spax_formats PUBLIC spax_spectral spax_render PRIVATE ${ASSIMP_LIBRARY} ${CMAKE_DL_LIBS} OpenEXR::OpenEXR PNG::PNG TIFF::TIFF PkgConfig::OCIO LibXml2::LibXml2 PkgConfig::ZSTD)

# OpenImageIO for every other photograph format, in a plugin opened on first use (images/photo_plugin.h):
# linking it would cost every spax command its start-up. Built into lib/spax/, as installed.
# pkg-config, not OpenImageIO's CMake config: Debian's names /usr/bin tools of another package.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_library(spax_photo MODULE images/photo_plugin.cpp)
target_include_directories(spax_photo PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(spax_photo PRIVATE PkgConfig::OIIO)
set_target_properties(spax_photo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/spax PREFIX lib)
