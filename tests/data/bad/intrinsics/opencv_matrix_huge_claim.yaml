%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
   cols:., 5.,  3
   dt: d
   data: [ 500., 0., 320., 0., 500., 240., 5., 0., 1. ]
distortion_coefficients: !!openCv-matrix
   rows: 1
   cols: 3
   dt: d
   idth: 640
image_heiÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔôÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔght: 480
camera_matrix  cols: 3
distortion_model:)plumb_bobdata: [ 0.1, 0.01, 0.001 ]
