format: ringcal-dataset/1
target:
  outer_radius: 0.2
  inner_radius: 0.23
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
