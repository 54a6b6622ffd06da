# Header hygiene (CGAL's header self-sufficiency check): every public header under include/ReSy
# (except internal/) compiles alone, and all of them compile together in one translation unit, so
# no two headers define the same name. The translation units are generated here; the target is
# built by its ctest test (not by `all`), two compile jobs at a time.
file(GLOB_RECURSE RESY_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/ReSy/*.h)
list(FILTER RESY_PUBLIC_HEADERS EXCLUDE REGEX "^ReSy/internal/")
list(SORT RESY_PUBLIC_HEADERS)
set(RESY_ALL_HEADERS "")
set(RESY_HEADER_SOURCES "")
foreach(header ${RESY_PUBLIC_HEADERS})
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/alone/${name}.cpp)
  # Twice: the second inclusion checks the include guard.
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n" @ONLY)
  list(APPEND RESY_HEADER_SOURCES ${source})
  string(APPEND RESY_ALL_HEADERS "#include <${header}>\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp CONTENT "${RESY_ALL_HEADERS}" @ONLY)
add_library(resy_header_check OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp ${RESY_HEADER_SOURCES})
target_link_libraries(resy_header_check PRIVATE ReSy::resy)
resy_set_warnings(resy_header_check)
list(LENGTH RESY_PUBLIC_HEADERS RESY_PUBLIC_HEADER_COUNT)
add_test(NAME "headers: the ${RESY_PUBLIC_HEADER_COUNT} public headers compile alone and together"
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target resy_header_check --parallel 2)
