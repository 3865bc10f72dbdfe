# A program outside spax that relights a .spax material: built against an installed spax
# (cmake -S examples/relight -B b -DCMAKE_PREFIX_PATH=<spax prefix>), never against its build tree.
cmake_minimum_required(VERSION 3.25)
project(spax_relight LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(spax 0.1 CONFIG REQUIRED)
add_executable(relight relight.cpp)
target_link_libraries(relight PRIVATE spax::formats spax::render)
