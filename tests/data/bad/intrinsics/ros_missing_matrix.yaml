image_width: 640
image_height: 480
distortion_model: plumb_bob
