# A program outside spax that computes CIELAB of measured spectra: built against an installed spax.
cmake_minimum_required(VERSION 3.25)
project(spax_lab LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(spax 0.1 CONFIG REQUIRED)
add_executable(lab lab.cpp)
target_link_libraries(lab PRIVATE spax::formats spax::spectral)
