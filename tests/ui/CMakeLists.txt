find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)
ringcal_test(ringcal_ui_tests ui OWN_MAIN
  SOURCES main_window_test.cpp
  LIBS ringcal_ui Qt5::Test)
