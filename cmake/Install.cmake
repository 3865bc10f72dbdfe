# `cmake --install build --prefix P`: bin/spax and bin/spax-bench, the four libraries with their
# public headers under include/spax/, the CMake package (find_package(spax)), lib/spax/ (the
# photo plugin), share/spax/ (three.js), and the Python package when it is built. Everything
# finds everything else relative to itself, so P can be moved. `cpack -G DEB` (scripts/package)
# packs the same tree for /usr.
include(CMakePackageConfigHelpers)

set(spax_libraries spax_spectral spax_render spax_fit spax_formats)
foreach(lib IN LISTS spax_libraries)
  string(REPLACE "spax_" "" short ${lib})
  add_library(spax::${short} ALIAS ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short} INSTALL_RPATH "$ORIGIN"
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
endforeach()
set(spax_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/spax)

install(TARGETS spax spax-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS spax_photo spax_poisson LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/spax)
if(TARGET spax_mpi)
  install(TARGETS spax_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/spax)
endif()
install(TARGETS ${spax_libraries} EXPORT spaxTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY spectral render fit formats DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spax FILES_MATCHING PATTERN "*.hpp")
install(FILES include/spax/spax.hpp ${CMAKE_BINARY_DIR}/include/spax/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spax)
install(DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/spax/ DESTINATION ${CMAKE_INSTALL_DATADIR}/spax)

if(BUILD_SHARED_LIBS)
  # A static build's libraries would need their private dependencies found by every user too.
  install(EXPORT spaxTargets NAMESPACE spax:: DESTINATION ${spax_cmake_dir})
  configure_package_config_file(cmake/spaxConfig.cmake.in ${CMAKE_BINARY_DIR}/spaxConfig.cmake INSTALL_DESTINATION ${spax_cmake_dir})
  # 0.x: a minor release may change the API, so only the same major.minor is compatible.
  write_basic_package_version_file(${CMAKE_BINARY_DIR}/spaxConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_BINARY_DIR}/spaxConfig.cmake ${CMAKE_BINARY_DIR}/spaxConfigVersion.cmake DESTINATION ${spax_cmake_dir})
endif()

# The Debian package (scripts/package): its dependencies from the shared libraries it links.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME spax)
set(CPACK_PACKAGE_VENDOR "spax")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "measured, multi-spectral material appearance: library, command line and Python module")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "spax maintainers <spax@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Building against the headers needs Eigen; the Python module needs numpy.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev, python3-numpy")
include(CPack)
