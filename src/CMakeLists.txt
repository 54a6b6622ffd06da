# The compiled core, one static library per layer (the folders mirror include/ReSy/), declared
# explicitly below with the layers it stands on:
#   resy_core (exported as ReSy::surface) = src/*.cpp, src/internal/, src/surface/: the foundation
#   resy_<layer> (ReSy::<layer>) for the other folders
#   ReSy::resy = all of them (what applications and the CLI link)
# tools/include_graph.py checks the #include lines of every layer against these dependencies.
include(GNUInstallDirs)

add_library(resy INTERFACE)
add_library(ReSy::resy ALIAS resy)
set_target_properties(resy PROPERTIES EXPORT_NAME resy)
set(RESY_EXPORTED_LAYERS "" CACHE INTERNAL "")

# resy_layer(<name> [EXPORT_NAME <exported>] [DIRECTORIES <dirs>] [DEPENDS <targets>])
# builds static library resy_<name> from the .cpp files of the directories (default: <name>),
# linking DEPENDS publicly; a src/<name>/CMakeLists.txt may add external libraries.
function(resy_layer name)
  cmake_parse_arguments(L "" "EXPORT_NAME" "DIRECTORIES;DEPENDS" ${ARGN})
  if(NOT L_EXPORT_NAME)
    set(L_EXPORT_NAME ${name})
  endif()
  if(NOT L_DIRECTORIES)
    set(L_DIRECTORIES ${name})
  endif()
  set(sources)
  foreach(directory ${L_DIRECTORIES})
    file(GLOB directory_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${directory}/*.cpp)
    list(APPEND sources ${directory_sources})
  endforeach()
  set(target resy_${name})
  add_library(${target} STATIC ${sources})
  add_library(ReSy::${L_EXPORT_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${L_EXPORT_NAME})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Private headers (src/internal/geometry.h, src/<layer>/*.h) are included as "layer/name.h".
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${L_DEPENDS})
  resy_set_warnings(${target})
  target_link_libraries(resy INTERFACE ${target})
  set(RESY_EXPORTED_LAYERS "${RESY_EXPORTED_LAYERS};${target}" CACHE INTERNAL "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt)
  endif()
endfunction()

configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/ReSy/version.h @ONLY)

resy_layer(core EXPORT_NAME surface DIRECTORIES . internal surface DEPENDS CGAL::CGAL Eigen3::Eigen)
resy_layer(IO DEPENDS resy_core)
resy_layer(shapes DEPENDS resy_core)
resy_layer(repair DEPENDS resy_core)
resy_layer(field DEPENDS resy_core)
# Render and topology trace on the field layer's one tracer core (src/field/face_charts.h,
# surface_walker.h, private headers); topology also takes fields.
resy_layer(topology DEPENDS resy_field)
resy_layer(render DEPENDS resy_field)
resy_layer(param DEPENDS resy_field)
resy_layer(remesh DEPENDS resy_param resy_field resy_IO)
resy_layer(cover DEPENDS resy_param resy_field)
resy_layer(design DEPENDS resy_shapes resy_IO)
resy_layer(synthesis DEPENDS resy_param resy_render resy_field resy_topology)

# ---- install: the layers, the headers, the package configuration ---------------------------------
string(REGEX REPLACE "^;" "" RESY_EXPORTED_LAYERS "${RESY_EXPORTED_LAYERS}")
install(TARGETS ${RESY_EXPORTED_LAYERS} resy EXPORT ReSyTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ReSy DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/ReSy/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ReSy)
set(RESY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ReSy)
install(EXPORT ReSyTargets NAMESPACE ReSy:: DESTINATION ${RESY_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ReSyConfig.cmake.in ${PROJECT_BINARY_DIR}/ReSyConfig.cmake
                              INSTALL_DESTINATION ${RESY_CMAKE_DIR})
# 0.x: a minor version may break the API (CHANGES.md marks it), so only the same minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ReSyConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ReSyConfig.cmake ${PROJECT_BINARY_DIR}/ReSyConfigVersion.cmake DESTINATION ${RESY_CMAKE_DIR})
