add_executable(spax-bench main.cpp)
target_link_libraries(spax-bench PRIVATE spax_spectral)
