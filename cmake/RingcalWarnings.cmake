# Warnings for ringcal's own targets (never for third-party headers, which come in as SYSTEM).
function(ringcal_warnings target)
  # -Wshadow=local is GCC's; clang (the fuzz build, tests/fuzz) has no such option.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
  if(RINGCAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Sources that use std::regex: GCC's -Wmaybe-uninitialized misfires inside libstdc++'s <regex>
# when the sanitizers instrument it (packaging/sanitize.sh), so only there it is off for them.
function(ringcal_regex_sources)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
endfunction()
