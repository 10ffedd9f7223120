# One libFuzzer target per reader of files that come from elsewhere. Built only by
# tests/fuzz/run.sh (clang, the whole tree compiled with -fsanitize=fuzzer-no-link plus ASan and
# UBSan, so the coverage reaches into ringcal_core where the checks live).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RINGCAL_BUILD_FUZZ needs clang (libFuzzer): run tests/fuzz/run.sh")
endif()
foreach(target manifest intrinsics result session pcd ply kitti image)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ringcal_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  ringcal_warnings(fuzz_${target})
endforeach()
