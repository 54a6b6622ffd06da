# Benchmarks: standalone programs that print figures (never part of ctest).
file(GLOB RESY_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(bench ${RESY_BENCHMARKS})
  get_filename_component(name ${bench} NAME_WE)
  add_executable(${name} ${bench})
  target_link_libraries(${name} PRIVATE ReSy::resy)
endforeach()
# bench_field_scale times the private solvers too (src/field/linear_solver.h)
target_include_directories(bench_field_scale PRIVATE ${PROJECT_SOURCE_DIR}/src)
