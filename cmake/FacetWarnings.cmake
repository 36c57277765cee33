# One place for warning and sanitizer flags; every Facet target calls facet_target_defaults().
function(facet_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
  if(FACET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(FACET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
