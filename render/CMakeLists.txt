add_library(spax_render ward.cpp blinn_phong.cpp representation.cpp lambert_lobe_maps.cpp svbrdf_ward.cpp dichromatic.cpp heightfield.cpp scene.cpp
  renderer.cpp texel_footprint.cpp svbrdf_resample.cpp pixel_samples.cpp ward_ggx_fit.cpp nearest_svbrdf.cpp btf_dfmf.cpp btf_sampling.cpp btf_representation.cpp builtin_materials.cpp false_colour.cpp audit.cpp gray_code.cpp tac7.cpp virtual_scanner.cpp capture_geometry.cpp)
target_link_libraries(spax_render PUBLIC spax_spectral)
