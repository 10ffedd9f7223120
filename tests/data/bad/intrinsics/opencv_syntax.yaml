%YAML:1.0
---
camera_matrix: !!opencv-matrix
   rows: 3
  cols: [[[
