# libFuzzer targets, one per reader (clang only; see run_fuzzers.sh, which sets the sanitizer flags).
foreach(format OFF OBJ PLY_ASCII STL_ASCII)
  string(TOLOWER ${format} name)
  add_executable(fuzz_read_${name} fuzz_read.cpp)
  target_compile_definitions(fuzz_read_${name} PRIVATE RESY_FUZZ_FORMAT=${format})
  target_compile_options(fuzz_read_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_read_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_read_${name} PRIVATE resy_IO resy_core)
endforeach()
# The field-file and constraint-file readers (and what follows them) on one fixed surface.
add_executable(fuzz_field_files fuzz_field_files.cpp)
target_compile_options(fuzz_field_files PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_field_files PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_field_files PRIVATE resy_field resy_core)
