format: ringcal-result/1
T_camera_lidar: [[1, 0
