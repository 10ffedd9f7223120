find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
ringcal_test(ringcal_cli_tests e2e
  SOURCES calibrate_cli_test.cpp cli_test.cpp outputs_cli_test.cpp parameters_cli_test.cpp simulate_chessboard_cli_test.cpp simulate_cli_test.cpp study_cli_test.cpp trust_cli_test.cpp
  LIBS ringcal_core nlohmann_json::nlohmann_json opencv_imgproc)
add_dependencies(ringcal_cli_tests ringcal)
target_compile_definitions(ringcal_cli_tests PRIVATE RINGCAL_CLI="$<TARGET_FILE:ringcal>")
ringcal_regex_sources(calibrate_cli_test.cpp)
