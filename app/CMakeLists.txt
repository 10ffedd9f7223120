find_package(CLI11 REQUIRED)

add_library(ringcal_cli STATIC
  cli/cli_app.cpp
  cli/cmd_calibrate.cpp
  cli/cmd_check.cpp
  cli/cmd_detect.cpp
  cli/cmd_evaluate.cpp
  cli/cmd_export.cpp
  cli/cmd_intrinsics.cpp
  cli/cmd_overlay.cpp
  cli/cmd_simulate.cpp
  cli/cmd_study.cpp
  cli/dataset_argument.cpp
  cli/progress.cpp
)
target_include_directories(ringcal_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
target_link_libraries(ringcal_cli PUBLIC ringcal_core PRIVATE CLI11::CLI11 opencv_imgproc)
ringcal_warnings(ringcal_cli)

add_executable(ringcal ringcal_main.cpp)
target_link_libraries(ringcal PRIVATE ringcal_cli)
ringcal_warnings(ringcal)
install(TARGETS ringcal RUNTIME DESTINATION bin)
