# Built only with -DSPAX_FUZZ=ON and clang (scripts/fuzz does both).
add_executable(spax_reader_fuzz spax_reader_fuzz.cpp)
target_link_libraries(spax_reader_fuzz PRIVATE spax_formats spax_render spax_spectral)
target_link_options(spax_reader_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(spax_manifest_fuzz spax_manifest_fuzz.cpp ../spax_test_files.cpp)
target_include_directories(spax_manifest_fuzz PRIVATE ..)
target_link_libraries(spax_manifest_fuzz PRIVATE spax_formats spax_render spax_spectral)
target_link_options(spax_manifest_fuzz PRIVATE -fsanitize=fuzzer)
