camera_matrix:
  rows: 3
  cols: 3
  data: [.nan, 0, 320, 0, 500, 240, 0, 0, 1]
