# pkg-config, not find_package: Debian 12's OpenImageIOConfig.cmake names /usr/include/opencv4,
# which only exists when OpenCV is installed.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)

add_library(spax_formats atomic_file.cpp text_lines.cpp numeric_csv.cpp spectra_csv.cpp cgats.cpp spectra_file.cpp
  image_output.cpp display_transform.cpp)
target_link_libraries(spax_formats PUBLIC spax_spectral spax_render PRIVATE PkgConfig::OIIO PkgConfig::OCIO)
