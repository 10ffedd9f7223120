find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs imgproc)
# The engine's tests link no OpenCV image codecs: ringcal reads and writes PNG and JPEG itself
# (io/png_jpeg.h), and imgcodecs brings GDAL and some 120 libraries whose loading took two thirds
# of every test process's start (0.11 s against 0.05 s, measured with perf: the dynamic loader's
# symbol lookups). Only the codecs' own tests, which compare ringcal's with OpenCV's, take them.
find_package(nlohmann_json 3 REQUIRED)
ringcal_test(ringcal_core_tests core
  SOURCES
    accuracy_test.cpp
    bad_input_test.cpp
    calibration_test.cpp
    camera_fisheye_test.cpp
    camera_test.cpp
    chessboard_target_test.cpp
    chessboard_test.cpp
    circle_cost_test.cpp
    damaged_input_test.cpp
    dataset_test.cpp
    exports_test.cpp
    consistency_test.cpp
    corner_calibration_test.cpp
    extrinsic_test.cpp
    files_test.cpp
    staged_outputs_test.cpp
    image_io_test.cpp
    image_roi_test.cpp
    dense_hole_test.cpp
    hostile_input_test.cpp
    input_limits_test.cpp
    intrinsics_forms_test.cpp
    intrinsics_io_test.cpp
    joint_refine_test.cpp
    lidar_models_test.cpp
    lidar_spot_test.cpp
    lidar_roi_test.cpp
    lidar_test.cpp
    log_test.cpp
    odd_data_test.cpp
    options_check_test.cpp
    overlay_test.cpp
    projection_test.cpp
    real_chessboard_test.cpp
    reason_code_test.cpp
    result_io_test.cpp
    rigid3_test.cpp
    rotation_test.cpp
    scan_io_test.cpp
    second_target_test.cpp
    session_corners_test.cpp
    session_file_test.cpp
    session_joint_test.cpp
    session_accuracy_test.cpp
    session_uncertainty_test.cpp
    sim_chessboard_test.cpp
    sim_test.cpp
    study_test.cpp
    summary_text_test.cpp
    target_intrinsics_test.cpp
    unreadable_pose_files_test.cpp
  LIBS ringcal_core opencv_imgproc nlohmann_json::nlohmann_json)
target_compile_definitions(ringcal_core_tests PRIVATE RINGCAL_REAL_DATA="${RINGCAL_REAL_DATA}")
ringcal_regex_sources(damaged_input_test.cpp)

ringcal_test(ringcal_codec_tests core
  SOURCES image_header_test.cpp png_jpeg_test.cpp
  LIBS ringcal_core opencv_imgcodecs opencv_imgproc)
