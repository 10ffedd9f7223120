image_width: 640
image_height: 480
camera_matrix:
  rows: 3
  cols: 3
distortion_model: plumb_bob
