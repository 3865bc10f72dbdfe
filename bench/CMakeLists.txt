add_executable(spax-bench main.cpp colorimetry_bench.cpp relight_bench.cpp)
target_link_libraries(spax-bench PRIVATE spax_render spax_spectral)
