add_library(spax_render brdf/ward.cpp brdf/blinn_phong.cpp material/representation.cpp material/lambert_lobe_maps.cpp material/svbrdf_ward.cpp material/dichromatic.cpp surface/heightfield.cpp surface/tangent_field.cpp scene/scene.cpp
  scene/renderer.cpp material/texel_footprint.cpp surface/triangle_mesh.cpp surface/mesh_repair.cpp surface/convex_hull.cpp surface/mesh_ray_caster.cpp material/object.cpp material/heightfield_surface.cpp material/object_surface.cpp material/region_models.cpp material/builtin_objects.cpp material/svbrdf_resample.cpp scene/pixel_samples.cpp brdf/ward_ggx_fit.cpp material/nearest_svbrdf.cpp material/btf_dfmf.cpp material/btf_sampling.cpp material/btf_representation.cpp material/builtin_materials.cpp scene/false_colour.cpp scene/audit.cpp device/gray_code.cpp device/device_parts.cpp device/dome.cpp device/rotlite.cpp device/tac7.cpp device/band_response.cpp device/virtual_scanner.cpp device/capture_geometry.cpp device/holder_markers.cpp device/device_tolerance.cpp)
target_link_libraries(spax_render PUBLIC spax_spectral)
# Embree 3 casts the rays of whole objects (meshes): its BVH is faster and better tested than a
# hand-written one.
# Found as a plain library (as OpenCV is below), so the exported targets name no imported target.
find_path(EMBREE_INCLUDE embree3/rtcore.h REQUIRED)
find_library(EMBREE_LIBRARY embree3 REQUIRED)
target_include_directories(spax_render SYSTEM PRIVATE ${EMBREE_INCLUDE})
target_link_libraries(spax_render PRIVATE ${EMBREE_LIBRARY})
# OpenCV's aruco module (contrib; Debian has no CMake config for it) gives the holder markers'
# bitmaps, so the virtual scanner paints exactly the codes the calibration detects.
find_path(OPENCV_ARUCO_INCLUDE opencv2/aruco.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_ARUCO_LIBRARY opencv_aruco REQUIRED)
target_include_directories(spax_render SYSTEM PRIVATE ${OPENCV_ARUCO_INCLUDE})
target_link_libraries(spax_render PRIVATE ${OPENCV_ARUCO_LIBRARY} ${OPENCV_CORE_LIBRARY})
