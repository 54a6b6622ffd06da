# The field layer factorizes its connection Laplacians with CHOLMOD (SuiteSparse, supernodal
# Cholesky) when it is installed; without it the layer still builds and uses Eigen's SimplicialLDLT.
# Include this file from src/CMakeLists.txt after resy_layer() has created resy_field.
option(RESY_WITH_CHOLMOD "Factorize the field layer's systems with CHOLMOD when it is found" ON)
if(RESY_WITH_CHOLMOD)
  find_path(RESY_CHOLMOD_INCLUDE_DIR cholmod.h PATHS /usr/include/suitesparse /usr/local/include/suitesparse PATH_SUFFIXES suitesparse)
  find_library(RESY_CHOLMOD_LIBRARY cholmod)
endif()
if(RESY_WITH_CHOLMOD AND RESY_CHOLMOD_INCLUDE_DIR AND RESY_CHOLMOD_LIBRARY)
  message(STATUS "ReSy field layer: CHOLMOD found (${RESY_CHOLMOD_LIBRARY})")
  target_include_directories(resy_field SYSTEM PRIVATE ${RESY_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(resy_field PUBLIC ${RESY_CHOLMOD_LIBRARY})
  target_compile_definitions(resy_field PRIVATE RESY_HAS_CHOLMOD=1)
else()
  message(STATUS "ReSy field layer: CHOLMOD not found, sparse factorizations use Eigen SimplicialLDLT")
endif()
