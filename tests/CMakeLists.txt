find_package(GTest REQUIRED)
include(GoogleTest)

set(RINGCAL_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
# The workplace's real recordings (../shared/realdata beside the checkout); tests that need one
# skip where it is absent. RINGCAL_REAL_DATA in the environment overrides.
set(RINGCAL_REAL_DATA "${PROJECT_SOURCE_DIR}/../shared/realdata" CACHE PATH
    "Folder of real recordings (acfr-vlp16/...)")

# Scratch folders, test data paths and sample objects shared by every test binary.
add_library(ringcal_test_support STATIC support/test_util.cpp)
target_include_directories(ringcal_test_support PUBLIC support)
target_link_libraries(ringcal_test_support PUBLIC ringcal_core)
target_compile_definitions(ringcal_test_support PRIVATE RINGCAL_TEST_DATA="${RINGCAL_TEST_DATA}")
ringcal_warnings(ringcal_test_support)

# ringcal_test(NAME PREFIX [OWN_MAIN] SOURCES... [LIBS ...]): one GoogleTest binary whose tests register with
# CTest as PREFIX/Suite.Name (core/..., ui/..., e2e/...).
function(ringcal_test name prefix)
  cmake_parse_arguments(ARG "OWN_MAIN" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set(main GTest::gtest_main)
  if(ARG_OWN_MAIN)
    set(main "")
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest ${main} GTest::gmock
    ringcal_test_support ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE RINGCAL_TEST_DATA="${RINGCAL_TEST_DATA}"
    RINGCAL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  ringcal_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${prefix}/" DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RINGCAL_TEST_DATA=${RINGCAL_TEST_DATA}")
endfunction()

add_subdirectory(core)
add_subdirectory(e2e)
if(RINGCAL_BUILD_GUI)
  add_subdirectory(ui)
endif()

# The Debian package made from this build, unpacked and run (tests/package/). With the workbench
# it runs ringcal-gui too, so it needs the display the ui/ tests need, and carries their prefix.
if(RINGCAL_BUILD_GUI)
  set(package_prefix ui)
else()
  set(package_prefix e2e)
endif()
add_test(NAME ${package_prefix}/Package.DebianPackageInstallsAndRuns
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/debian_package_test.sh ${CMAKE_BINARY_DIR}
    ${RINGCAL_BUILD_GUI} ${PROJECT_SOURCE_DIR})
