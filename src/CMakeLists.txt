# The compiled core, one static library per layer (the folders mirror include/ReSy/):
#   resy_core  = src/*.cpp, src/internal/, src/surface/ (the foundation every layer stands on)
#   resy_<layer> for every other folder of src/, each linking resy_core
#   ReSy::resy = all of them (what applications and the CLI link)
function(resy_add_layer target)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  # Private headers (src/internal/geometry.h, src/<layer>/*.h) are included as "layer/name.h".
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_17)
  resy_set_warnings(${target})
endfunction()

file(GLOB RESY_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/surface/*.cpp)
add_library(resy_core STATIC ${RESY_CORE_SOURCES})
target_link_libraries(resy_core PUBLIC CGAL::CGAL Eigen3::Eigen)
resy_add_layer(resy_core)

add_library(resy INTERFACE)
add_library(ReSy::resy ALIAS resy)
target_link_libraries(resy INTERFACE resy_core)

file(GLOB RESY_LAYER_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT RESY_LAYER_DIRS)
foreach(layer ${RESY_LAYER_DIRS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${layer} AND NOT layer MATCHES "^(internal|surface)$")
    file(GLOB_RECURSE layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
    if(layer_sources)
      add_library(resy_${layer} STATIC ${layer_sources})
      target_link_libraries(resy_${layer} PUBLIC resy_core)
      resy_add_layer(resy_${layer})
      target_link_libraries(resy INTERFACE resy_${layer})
    endif()
  endif()
endforeach()
# Layers that stand on other layers besides the core. Both render and topology trace on the
# field layer's one tracer core (src/field/face_charts.h, surface_walker.h, private headers);
# topology also takes fields. tools/include_graph.py checks the #include lines against this list.
set(RESY_LAYER_DEPENDS_render resy_field)
set(RESY_LAYER_DEPENDS_topology resy_field)
set(RESY_LAYER_DEPENDS_param resy_field)
foreach(layer ${RESY_LAYER_DIRS})
  if(TARGET resy_${layer} AND DEFINED RESY_LAYER_DEPENDS_${layer})
    foreach(dependency ${RESY_LAYER_DEPENDS_${layer}})
      if(TARGET ${dependency})
        target_link_libraries(resy_${layer} PUBLIC ${dependency})
      endif()
    endforeach()
  endif()
  # A layer may add its own build settings (external libraries) in src/<layer>/CMakeLists.txt.
  if(TARGET resy_${layer} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
  endif()
endforeach()

# Layers may call each other (the field layer uses the generators in tests, the CLI uses all):
# static libraries resolve in link order, so list every layer twice.
get_target_property(RESY_ALL_LAYERS resy INTERFACE_LINK_LIBRARIES)
target_link_libraries(resy INTERFACE ${RESY_ALL_LAYERS})
