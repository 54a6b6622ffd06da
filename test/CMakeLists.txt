# One Catch2 executable per layer (test/<layer>/*.cpp), so each layer builds and runs on its own.
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(Catch)

add_library(resy_test_support STATIC support/main.cpp support/test_data.cpp support/hand_made.cpp)
target_include_directories(resy_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(resy_test_support PUBLIC resy_core Catch2::Catch2)
target_compile_definitions(resy_test_support PRIVATE
  RESY_DEFAULT_EXTERNAL_DATA="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# Layers whose tests use other layers.
set(RESY_TEST_LINK_field resy_field resy_shapes resy_IO)
set(RESY_TEST_LINK_topology resy_topology resy_field resy_shapes)
set(RESY_TEST_LINK_render resy_render resy_field resy_shapes)
set(RESY_TEST_LINK_param resy_param resy_field resy_shapes nlohmann_json::nlohmann_json)
set(RESY_TEST_LINK_design resy_design resy_render resy_field resy_shapes resy_IO nlohmann_json::nlohmann_json)
set(RESY_TEST_LINK_synthesis resy_synthesis resy_param resy_render resy_topology resy_field resy_shapes nlohmann_json::nlohmann_json)
set(RESY_TEST_LINK_cover resy_cover resy_render resy_param resy_field resy_shapes resy_IO nlohmann_json::nlohmann_json)
set(RESY_TEST_LINK_tool resy_core nlohmann_json::nlohmann_json) # runs the resy binary
set(RESY_TEST_LINK_remesh resy_remesh resy_param resy_field resy_shapes resy_IO nlohmann_json::nlohmann_json)
set(RESY_TEST_LINK_view resy_render resy_field resy_shapes resy_IO nlohmann_json::nlohmann_json) # runs resy view/serve and chromium

file(GLOB RESY_TEST_LAYERS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(layer ${RESY_TEST_LAYERS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${layer} AND NOT layer MATCHES "^(support|fuzz|consumer|headers)$")
    file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
    if(layer_sources)
      add_executable(resy_tests_${layer} ${layer_sources})
      # Each layer's tests link that layer (and what RESY_TEST_LINK_<layer> adds), so a layer
      # builds and tests on its own while others are being changed.
      target_link_libraries(resy_tests_${layer} PRIVATE resy_test_support)
      # white-box tests may include the private headers beside the sources
      target_include_directories(resy_tests_${layer} PRIVATE ${PROJECT_SOURCE_DIR}/src)
      if(DEFINED RESY_TEST_LINK_${layer})
        target_link_libraries(resy_tests_${layer} PRIVATE ${RESY_TEST_LINK_${layer}})
      elseif(TARGET resy_${layer})
        target_link_libraries(resy_tests_${layer} PRIVATE resy_${layer})
      endif()
      resy_set_warnings(resy_tests_${layer})
      catch_discover_tests(resy_tests_${layer} TEST_PREFIX "${layer}: "
        PROPERTIES ENVIRONMENT "RESY_BINARY=${PROJECT_BINARY_DIR}/demo/resy")
    endif()
  endif()
endforeach()
# `resy --version` is checked against project(ReSy VERSION ...)
if(TARGET resy_tests_tool)
  target_compile_definitions(resy_tests_tool PRIVATE RESY_PROJECT_VERSION="${PROJECT_VERSION}")
endif()
# The remesh tests reuse the quotient surfaces of the param tests (hemicube RP2, flat Klein bottle).
if(TARGET resy_tests_remesh)
  target_sources(resy_tests_remesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/param/param_test_support.cpp)
  target_include_directories(resy_tests_remesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/param)
endif()

# Every public header alone and all of them together (a compile check run by ctest).
add_subdirectory(headers)
# The cover tests build their quotient models (hemicube RP², flat Klein bottle) with the param test support.
if(TARGET resy_tests_cover)
  target_sources(resy_tests_cover PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/param/param_test_support.cpp)
  target_include_directories(resy_tests_cover PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/param)
endif()
