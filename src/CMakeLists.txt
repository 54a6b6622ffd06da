# The compiled core: one library, sources grouped by layer (the folders mirror include/ReSy/).
file(GLOB_RECURSE RESY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(resy ${RESY_SOURCES})
add_library(ReSy::resy ALIAS resy)
target_include_directories(resy PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(resy PUBLIC CGAL::CGAL Eigen3::Eigen)
target_compile_features(resy PUBLIC cxx_std_17)
resy_set_warnings(resy)
