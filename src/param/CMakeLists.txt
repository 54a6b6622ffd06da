# The parameterization layer factorizes its reduced energy with CHOLMOD (SuiteSparse) when it is
# installed, found as src/field/CMakeLists.txt finds it (the same cached variables and option);
# without it the layer uses Eigen's SimplicialLDLT.
option(RESY_WITH_CHOLMOD "Factorize the field layer's systems with CHOLMOD when it is found" ON)
if(RESY_WITH_CHOLMOD)
  find_path(RESY_CHOLMOD_INCLUDE_DIR cholmod.h PATHS /usr/include/suitesparse /usr/local/include/suitesparse PATH_SUFFIXES suitesparse)
  find_library(RESY_CHOLMOD_LIBRARY cholmod)
endif()
if(RESY_WITH_CHOLMOD AND RESY_CHOLMOD_INCLUDE_DIR AND RESY_CHOLMOD_LIBRARY)
  target_include_directories(resy_param SYSTEM PRIVATE ${RESY_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(resy_param PUBLIC ${RESY_CHOLMOD_LIBRARY})
  target_compile_definitions(resy_param PRIVATE RESY_PARAM_HAS_CHOLMOD=1)
endif()
