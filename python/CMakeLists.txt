# The `resy` Python module (pybind11 over numpy arrays), built when Debian's python3-pybind11 is
# found. ctest runs python/test_resy.py against the module in the build tree.
# Debian's pybind11 and numpy belong to Debian's interpreter: prefer it over one found first on PATH.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
include(GNUInstallDirs)
find_package(Python3 COMPONENTS Interpreter Development)
if(NOT Python3_FOUND)
  message(STATUS "ReSy: Python 3 development files not found, the resy Python module is not built")
  return()
endif()
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
find_package(pybind11 CONFIG QUIET HINTS /usr/lib/cmake/pybind11)
if(NOT pybind11_FOUND)
  message(STATUS "ReSy: pybind11 not found (Debian: python3-pybind11), the resy Python module is not built")
  return()
endif()

pybind11_add_module(resy_python MODULE resy_module.cpp)
set_target_properties(resy_python PROPERTIES OUTPUT_NAME resy LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(resy_python PRIVATE ReSy::resy)
target_compile_definitions(resy_python PRIVATE RESY_PROJECT_VERSION="${PROJECT_VERSION}")
if(NOT RESY_SANITIZE)
  # Python itself is not built with the sanitizers; the module test runs in the normal build only.
  if(RESY_BUILD_TESTS)
    add_test(NAME "python: import resy, Poincare-Hopf on a Klein bottle, topology and pictures"
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_resy.py)
    set_tests_properties("python: import resy, Poincare-Hopf on a Klein bottle, topology and pictures"
                         PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
  endif()
endif()
# Installed where Debian's interpreter looks for local modules of a prefix: <prefix>/lib/python3/dist-packages
# (for a prefix other than /usr/local, add that folder to PYTHONPATH).
install(TARGETS resy_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
set(RESY_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
