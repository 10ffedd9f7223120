camera_matrix:
  rows: 3
  cols: 3
  data: [a, b, c, d, e, f, g, h, i]
