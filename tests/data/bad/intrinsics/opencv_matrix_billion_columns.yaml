%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 1000000000
   dt: d
   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]
