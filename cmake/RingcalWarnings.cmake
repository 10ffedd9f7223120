# Warnings for ringcal's own targets (never for third-party headers, which come in as SYSTEM).
function(ringcal_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
    -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
  if(RINGCAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
