# ringcal_ui: the Qt5 workbench. It knows core; core never knows it.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
# Debian's VTK 9 config looks for MPI's C headers; then the modules the 3D lidar view needs.
find_package(MPI COMPONENTS C QUIET)
find_package(VTK 9 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore
  CommonCore CommonDataModel FiltersSources InteractionStyle)

add_library(ringcal_ui STATIC
  compact_header.h
  export_dialog.cpp
  export_dialog.h
  job_runner.cpp
  session_edits.cpp
  job_runner.h
  lidar_view.cpp
  lidar_view_scene.cpp
  vtk_shapes.cpp
  lidar_view.h
  main_window.cpp
  main_window.h
  main_window_guide.cpp
  main_window_menus.cpp
  main_window_open.cpp
  pose_advice.h
  main_window_report.cpp
  main_window_roi.cpp
  main_window_session.cpp
  main_window_undo.cpp
  main_window_views.cpp
  pose_pictures.cpp
  pose_pictures.h
  pose_table_model.cpp
  pose_table_model.h
  picture_view.cpp
  picture_view.h
  parameters_panel.cpp
  parameters_panel.h
  residual_chart.cpp
  residual_chart.h
  start_page.cpp
  start_page.h
  value_command.h
)
set_target_properties(ringcal_ui PROPERTIES AUTOMOC ON)
target_include_directories(ringcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ringcal_ui PUBLIC ringcal_core Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE Qt5::Concurrent)
vtk_module_autoinit(TARGETS ringcal_ui MODULES ${VTK_LIBRARIES})
target_compile_definitions(ringcal_ui PRIVATE
  RINGCAL_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/resources/sample")
ringcal_warnings(ringcal_ui)

# The window icon comes compiled in (resources/ringcal.qrc), so it shows wherever the program runs.
add_executable(ringcal-gui ${PROJECT_SOURCE_DIR}/app/ringcal_gui_main.cpp
  ${PROJECT_SOURCE_DIR}/resources/ringcal.qrc)
set_target_properties(ringcal-gui PROPERTIES AUTORCC ON)
target_link_libraries(ringcal-gui PRIVATE ringcal_ui)
# The command line's exit statuses (app/cli/cli_app.h, a header of constants only).
target_include_directories(ringcal-gui PRIVATE ${PROJECT_SOURCE_DIR}/app)
ringcal_warnings(ringcal-gui)
install(TARGETS ringcal-gui RUNTIME DESTINATION bin)
