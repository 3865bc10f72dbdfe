cmake_minimum_required(VERSION 3.25)
project(spax VERSION 0.1.0 LANGUAGES CXX)

# Release unless the user asks otherwise: spax is numerical code and is slow without optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The build tree is laid out as an install is (bin/, lib/, lib/spax/, share/spax/), so the same
# relative lookups (formats/base/install_layout.hpp) and RPATHs work in both, and an installed
# prefix can be moved.
include(GNUInstallDirs)
option(SPAX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPAX_FUZZ "Build the libFuzzer targets (needs clang; implies the sanitizers)" OFF)
# Sanitizer builds stay static: one instrumented executable per test, no Python module.
if(SPAX_SANITIZE OR SPAX_FUZZ)
  set(spax_shared_default OFF)
else()
  set(spax_shared_default ON)
endif()
option(BUILD_SHARED_LIBS "spax's libraries as shared objects (what find_package users and Python load)" ${spax_shared_default})
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH spax_bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${spax_bin_to_lib}")  # executables; the libraries set $ORIGIN
if(BUILD_SHARED_LIBS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Calls inside a library stay inlinable, as in a static build: nothing interposes spax's symbols.
  add_compile_options(-fno-semantic-interposition)
endif()

# spax/version.hpp: the version macros, generated into the build tree and installed.
set(SPAX_FORMAT_VERSION_MAJOR 1)
set(SPAX_FORMAT_VERSION_MINOR 1)
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/include/spax/version.hpp @ONLY)

add_compile_options(-Wall -Wextra)
if(SPAX_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(SPAX_SANITIZE ON)
endif()
if(SPAX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Catch2 REQUIRED)
find_package(PkgConfig REQUIRED)

# The CIE tables in data/ are compiled into the library, so the binary needs no data path.
include(cmake/EmbedData.cmake)
spax_embed_data(${CMAKE_BINARY_DIR}/generated/embedded_data.cpp
  ${CMAKE_SOURCE_DIR}/data/cie1931_2deg_xyz_cmf_1nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie1964_10deg_xyz_cmf_1nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_daylight_basis_S0_S1_S2_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminant_A_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminant_D50_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminant_D65_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminants_F1-F12_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminants_FL3.1-FL3.15_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminants_HP1-HP5_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminants_ID65_ID50_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_illuminants_LED_5nm.csv
  ${CMAKE_SOURCE_DIR}/data/cie_tcs_5nm.csv)

add_subdirectory(spectral)
add_subdirectory(render)
add_subdirectory(fit)
add_subdirectory(formats)
add_subdirectory(cli)
add_subdirectory(bench)
add_subdirectory(python)
include(cmake/ManPages.cmake)
include(cmake/Install.cmake)

enable_testing()
add_subdirectory(tests)
if(SPAX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
