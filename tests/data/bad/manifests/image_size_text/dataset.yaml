format: ringcal-dataset/1
camera:
  image_width: wide
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
