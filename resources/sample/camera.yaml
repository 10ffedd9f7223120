%YAML:1.0
---
# Camera intrinsics written by ringcal (pinhole, OpenCV distortion order).
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 820., 0., 3.2339999999999998e+02, 0., 805.,
       2.3869999999999999e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
