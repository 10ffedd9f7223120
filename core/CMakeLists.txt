# ringcal_core: the calibration engine. Qt-free and VTK-free, so the CLI and the tests build and
# run without a display. cmake/RingcalCoreLinkCheck.cmake fails the configure step if a Qt or VTK
# target ever reaches this library's link interface.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
include(RingcalPcl)

configure_file(common/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.h @ONLY)

add_library(ringcal_core STATIC
  camera/camera_detector.cpp
  camera/chessboard.cpp
  camera/chessboard_pose.cpp
  camera/corner_calibration.cpp
  camera/circle_pose.cpp
  camera/ellipse.cpp
  camera/edge_correlation.cpp
  camera/ellipse_fit.cpp
  camera/intrinsics.cpp
  camera/pinhole_view.cpp
  camera/projection.cpp
  camera/ring_absence.cpp
  camera/ring_segmentation.cpp
  camera/target_intrinsics.cpp
  common/files.cpp
  common/reason.cpp
  common/status.cpp
  common/option_check.cpp
  common/staged_outputs.cpp
  common/text_limits.cpp
  common/log.cpp
  common/quiet_libraries.cpp
  domain/dataset.cpp
  domain/target.cpp
  extrinsic/accuracy.cpp
  extrinsic/arun.cpp
  extrinsic/calibrate.cpp
  extrinsic/calibrate_influence.cpp
  extrinsic/calibrate_options.cpp
  extrinsic/calibrate_solve.cpp
  extrinsic/consensus.cpp
  extrinsic/consistency.cpp
  extrinsic/covariance.cpp
  extrinsic/icp_reference.cpp
  extrinsic/joint_refine.cpp
  extrinsic/matches.cpp
  extrinsic/next_pose.cpp
  extrinsic/pose_pair.cpp
  extrinsic/refine.cpp
  geometry/rigid3.cpp
  geometry/rotation.cpp
  io/dataset_manifest.cpp
  io/dataset_pairing.cpp
  io/image_header.cpp
  io/image_io.cpp
  io/opencv_codecs.cpp
  io/png_jpeg.cpp
  io/intrinsics_forms.cpp
  io/intrinsics_io.cpp
  io/opencv_matrix.cpp
  io/result_io.cpp
  io/result_json.cpp
  io/scan_io.cpp
  io/ply_header.cpp
  io/scan_pcd.cpp
  io/target_yaml.cpp
  io/export_kitti.cpp
  io/export_opencv.cpp
  io/export_ros.cpp
  io/exports.cpp
  io/yaml_util.cpp
  lidar/beams.cpp
  lidar/board_finder.cpp
  lidar/board_rectangle.cpp
  lidar/circle_fit.cpp
  lidar/dense_border.cpp
  lidar/dense_hole.cpp
  lidar/hole_border.cpp
  lidar/hole_posterior.cpp
  lidar/hole_verdicts.cpp
  lidar/lidar_detector.cpp
  lidar/lidar_spot.cpp
  lidar/dark_returns.cpp
  lidar/plain_board.cpp
  lidar/point_grid.cpp
  lidar/ransac_plane.cpp
  pipeline/board_pose.cpp
  pipeline/detections_json.cpp
  pipeline/overlay.cpp
  pipeline/report_html.cpp
  pipeline/ring_pair.cpp
  pipeline/session.cpp
  pipeline/session_accuracy.cpp
  pipeline/session_detect.cpp
  pipeline/session_intrinsics.cpp
  pipeline/session_corners.cpp
  pipeline/session_joint.cpp
  pipeline/parameter_list.cpp
  pipeline/parameters.cpp
  pipeline/pose_regions.cpp
  pipeline/pose_spread.cpp
  pipeline/session_file.cpp
  pipeline/session_options.cpp
  pipeline/session_gates.cpp
  pipeline/summary_json.cpp
  pipeline/summary_text.cpp
  sim/camera_sim.cpp
  sim/contours.cpp
  sim/lidar_presets.cpp
  sim/lidar_sim.cpp
  sim/pose_sampler.cpp
  sim/scene.cpp
  sim/simulation_options.cpp
  sim/simulator.cpp
  sim/study.cpp
  sim/study_plot.cpp
  sim/study_report.cpp
)
add_library(ringcal::core ALIAS ringcal_core)
target_include_directories(ringcal_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ringcal_core
  PUBLIC Eigen3::Eigen opencv_core spdlog::spdlog Ceres::ceres Threads::Threads
  PRIVATE opencv_imgproc opencv_calib3d yaml-cpp PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS}
          nlohmann_json::nlohmann_json ringcal::pcl)

# OpenCV's image codecs (BMP, TIFF, PNM) as a plugin loaded on first use (io/opencv_codecs.h):
# linked into the engine they load GDAL and some 120 libraries into every run.
add_library(ringcal_opencv_codecs MODULE io/opencv_codecs_plugin.cpp)
target_link_libraries(ringcal_opencv_codecs PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(ringcal_opencv_codecs PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
ringcal_warnings(ringcal_opencv_codecs)
add_dependencies(ringcal_core ringcal_opencv_codecs)
set_property(SOURCE io/opencv_codecs.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  RINGCAL_OPENCV_CODECS_BUILT_AT="$<TARGET_FILE:ringcal_opencv_codecs>"
  RINGCAL_BUILD_TREE="${CMAKE_BINARY_DIR}")
install(TARGETS ringcal_opencv_codecs LIBRARY DESTINATION lib/ringcal)
set_target_properties(ringcal_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
ringcal_warnings(ringcal_core)

include(RingcalCoreLinkCheck)
