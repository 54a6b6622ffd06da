# A project that uses an installed ReSy as a CGAL user would: only find_package(ReSy). .ci/run
# configures it with -DCMAKE_PREFIX_PATH=<prefix> against a fresh install and runs both programs.
cmake_minimum_required(VERSION 3.20)
project(resy_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ReSy 0.1 REQUIRED)
find_package(CGAL REQUIRED)

add_executable(moebius_soup moebius_soup.cpp)
target_link_libraries(moebius_soup PRIVATE ReSy::field ReSy::shapes ReSy::IO CGAL::CGAL)
add_executable(polyhedron_torus polyhedron_torus.cpp)
target_link_libraries(polyhedron_torus PRIVATE ReSy::resy CGAL::CGAL)
