# clusterlab_set_warnings(target): the project's warning flags; errors with
# CLUSTERLAB_WERROR (on in CI).
function(clusterlab_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion)
    if(CLUSTERLAB_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${CLUSTERLAB_WERROR}>:/WX>)
  endif()
endfunction()
