# Accuracy and speed benchmarks: their numbers go into the notes, not into test assertions.
add_executable(ringcal_bench_lidar lidar_accuracy.cpp)
target_link_libraries(ringcal_bench_lidar PRIVATE ringcal_core)
ringcal_warnings(ringcal_bench_lidar)

add_executable(ringcal_bench_camera camera_accuracy.cpp)
target_link_libraries(ringcal_bench_camera PRIVATE ringcal_core)
ringcal_warnings(ringcal_bench_camera)

add_executable(ringcal_bench_extrinsic extrinsic_accuracy.cpp)
target_link_libraries(ringcal_bench_extrinsic PRIVATE ringcal_core)
ringcal_warnings(ringcal_bench_extrinsic)
