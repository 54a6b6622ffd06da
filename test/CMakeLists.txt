# One Catch2 executable per layer (test/<layer>/*.cpp), so each layer builds and runs on its own.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(resy_test_support STATIC support/main.cpp support/test_data.cpp support/hand_made.cpp)
target_include_directories(resy_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(resy_test_support PUBLIC ReSy::resy Catch2::Catch2)
target_compile_definitions(resy_test_support PRIVATE
  RESY_DEFAULT_EXTERNAL_DATA="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

file(GLOB RESY_TEST_LAYERS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(layer ${RESY_TEST_LAYERS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${layer} AND NOT layer STREQUAL "support")
    file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
    if(layer_sources)
      add_executable(resy_tests_${layer} ${layer_sources})
      target_link_libraries(resy_tests_${layer} PRIVATE resy_test_support)
      resy_set_warnings(resy_tests_${layer})
      catch_discover_tests(resy_tests_${layer} TEST_PREFIX "${layer}: "
        PROPERTIES ENVIRONMENT "RESY_BINARY=$<TARGET_FILE_DIR:resy>/../demo/resy")
    endif()
  endif()
endforeach()
