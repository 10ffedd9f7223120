find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)
find_package(nlohmann_json 3 REQUIRED)
ringcal_test(ringcal_ui_tests ui OWN_MAIN
  SOURCES basics_test.cpp chessboard_ui_test.cpp parameters_registry_test.cpp pose_advice_test.cpp regions_ui_test.cpp main_window_test.cpp pose_table_test.cpp
    layout_test.cpp picture_view_test.cpp reopening_test.cpp residual_chart_test.cpp trust_ui_test.cpp
    session_edits_test.cpp workbench_test.cpp workbench_views_test.cpp
    ui_test_main.cpp
  LIBS ringcal_ui Qt5::Test nlohmann_json::nlohmann_json)
add_dependencies(ringcal_ui_tests ringcal-gui)
target_compile_definitions(ringcal_ui_tests PRIVATE RINGCAL_GUI="$<TARGET_FILE:ringcal-gui>")
target_compile_definitions(ringcal_ui_tests PRIVATE RINGCAL_REAL_DATA="${RINGCAL_REAL_DATA}")
