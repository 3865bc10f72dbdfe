add_executable(spax main.cpp bracket_merge.cpp light_images.cpp lights_command.cpp scan_command.cpp scan_report.cpp fit_checkpoint.cpp demo_command.cpp demo_appearance.cpp demo_btf.cpp demo_page.cpp fit_images_command.cpp export_command.cpp view_command.cpp args.cpp number_arguments.cpp spectrum_source.cpp material_source.cpp
  display_output.cpp audit_report.cpp color_command.cpp render_command.cpp audit_command.cpp file_commands.cpp patterns_command.cpp capture_commands.cpp hdr_command.cpp color_calibrate_command.cpp geometry_command.cpp)
target_compile_definitions(spax PRIVATE SPAX_VERSION="${PROJECT_VERSION}" SPAX_THREE_JS_DEFAULT="${PROJECT_SOURCE_DIR}/node_modules/three/build/three.min.js")
target_link_libraries(spax PRIVATE spax_formats spax_fit spax_render spax_spectral)
add_dependencies(spax spax_photo)  # photographs other than PNG are read through it
