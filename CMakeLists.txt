cmake_minimum_required(VERSION 3.20)
project(ReSy VERSION 0.1.0 LANGUAGES CXX)

# N-way reflectional symmetry fields on non-orientable surfaces.
option(RESY_BUILD_TESTS "Build the Catch2 tests" ON)
option(RESY_BUILD_DEMOS "Build the resy command-line tool and the examples" ON)
option(RESY_BUILD_BENCHMARKS "Build the benchmarks in bench/" OFF)
option(RESY_BUILD_DOCS "Add the `doc` target (Doxygen manual)" OFF)
# CI exports RESY_STRICT=ON, so that the README's own build command is strict there as well.
if(DEFINED ENV{RESY_STRICT})
  set(RESY_STRICT_DEFAULT $ENV{RESY_STRICT})
else()
  set(RESY_STRICT_DEFAULT OFF)
endif()
option(RESY_STRICT "Treat warnings as errors (default: the environment variable RESY_STRICT, else OFF)"
       ${RESY_STRICT_DEFAULT})
option(RESY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RESY_BUILD_PYTHON "Build the resy Python module when pybind11 is found" ON)
option(RESY_PRECOMPILE_HEADERS "Precompile the heavy third-party headers of the resy tool (Boost.Program_options, nlohmann::json)" ON)
option(RESY_BUILD_FUZZERS "Build the libFuzzer targets in test/fuzz (clang; see test/fuzz/run_fuzzers.sh)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static layers are linked into the Python module and into users' shared libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(RESY_CCACHE ccache)
if(RESY_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RESY_CCACHE})
endif()

include(cmake/resy_warnings.cmake)

# CGAL brings GMP/MPFR for the exact kernels; Eigen is used by the numerical core.
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(src)

# Before demo/: the examples register their ctest tests there.
if(RESY_BUILD_TESTS)
  enable_testing()
endif()

if(RESY_BUILD_DEMOS)
  add_subdirectory(demo)
endif()

if(RESY_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RESY_BUILD_TESTS)
  add_subdirectory(test)
endif()

if(RESY_BUILD_DOCS)
  add_subdirectory(doc)
endif()

if(RESY_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

if(RESY_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
