# Warning and sanitizer flags for ReSy's own targets (dependencies come in as system includes).
function(resy_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(RESY_STRICT)
    target_compile_options(${target} PRIVATE -Werror)
    if(RESY_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 at -O1 with the sanitizers reports "maybe uninitialized" inside libstdc++ and CGAL
      # (std::regex's std::function members, CGAL::Constant_property_map): printed, not an error.
      target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()

if(RESY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
