# ringcal_ui: the Qt5 workbench. It knows core; core never knows it.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)

add_library(ringcal_ui STATIC
  export_dialog.cpp
  export_dialog.h
  job_runner.cpp
  job_runner.h
  main_window.cpp
  main_window.h
  pose_pictures.cpp
  pose_pictures.h
  pose_table_model.cpp
  pose_table_model.h
)
set_target_properties(ringcal_ui PROPERTIES AUTOMOC ON)
target_include_directories(ringcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ringcal_ui PUBLIC ringcal_core Qt5::Widgets)
target_compile_definitions(ringcal_ui PRIVATE
  RINGCAL_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/resources/sample")
ringcal_warnings(ringcal_ui)

add_executable(ringcal-gui ${PROJECT_SOURCE_DIR}/app/ringcal_gui_main.cpp)
target_link_libraries(ringcal-gui PRIVATE ringcal_ui)
ringcal_warnings(ringcal-gui)
install(TARGETS ringcal-gui RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sample DESTINATION share/ringcal)
