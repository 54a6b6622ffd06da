# The manual: Doxygen over doc/*.md, doc/Concepts and the public headers (target `doc`).
include(GNUInstallDirs)
find_package(Doxygen REQUIRED)
file(GLOB RESY_DOC_PAGES ${CMAKE_CURRENT_SOURCE_DIR}/*.md ${CMAKE_CURRENT_SOURCE_DIR}/PackageDescription.txt)
list(SORT RESY_DOC_PAGES)
set(RESY_DOC_INPUT_LIST ${RESY_DOC_PAGES} ${CMAKE_CURRENT_SOURCE_DIR}/Concepts ${PROJECT_SOURCE_DIR}/include/ReSy)
string(REPLACE ";" " " RESY_DOC_INPUT "${RESY_DOC_INPUT_LIST}")
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(doc
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Building the manual in ${CMAKE_CURRENT_BINARY_DIR}/html"
  VERBATIM)

# The manual is installed when it has been built (`cmake --build build --target doc` first).
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/html/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/manual OPTIONAL)
