format: ringcal-dataset/1
lidar:
  layers: [1, 2]
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
