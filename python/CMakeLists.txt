# import spax (pybind11 from Debian's python3-pybind11): lib/python3/dist-packages/spax/ in the
# build tree as installed, so PYTHONPATH=<prefix or build>/lib/python3/dist-packages works for both.
if(NOT BUILD_SHARED_LIBS)
  message(STATUS "spax: no Python module in a static build (it loads the shared libraries)")
  return()
endif()
# Debian's own Python (its numpy, and where dist-packages is), not one earlier in PATH (pyenv's).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
set(SPAX_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the Python the module is built for (tests/ runs pytest with it)")
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "spax: no Python module (needs python3-dev and python3-pybind11; scripts/setup installs them)")
  return()
endif()

set(SPAX_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING "where the spax Python package is installed, under the prefix")
set(spax_package ${CMAKE_BINARY_DIR}/${SPAX_PYTHON_DIR}/spax)
# NO_EXTRAS: no LTO (it would double the module's build time for calls that cross into libspax anyway).
pybind11_add_module(spax_python MODULE NO_EXTRAS module.cpp colour_bindings.cpp material_bindings.cpp command_bindings.cpp)
target_link_libraries(spax_python PRIVATE spax_cli)
file(RELATIVE_PATH spax_module_to_lib /${SPAX_PYTHON_DIR}/spax /${CMAKE_INSTALL_LIBDIR})
set_target_properties(spax_python PROPERTIES OUTPUT_NAME _spax LIBRARY_OUTPUT_DIRECTORY ${spax_package} INSTALL_RPATH "$ORIGIN/${spax_module_to_lib}")

set(spax_python_files __init__.py _spax.pyi py.typed)
foreach(f IN LISTS spax_python_files)
  configure_file(spax/${f} ${spax_package}/${f} COPYONLY)
endforeach()
install(TARGETS spax_python LIBRARY DESTINATION ${SPAX_PYTHON_DIR}/spax)
list(TRANSFORM spax_python_files PREPEND ${spax_package}/)
install(FILES ${spax_python_files} DESTINATION ${SPAX_PYTHON_DIR}/spax)
