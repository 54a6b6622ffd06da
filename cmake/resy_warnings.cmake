# Warning and sanitizer flags for ReSy's own targets (dependencies come in as system includes).
function(resy_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(RESY_STRICT)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(RESY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
