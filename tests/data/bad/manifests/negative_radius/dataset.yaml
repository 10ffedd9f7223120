format: ringcal-dataset/1
target:
  outer_radius: 0.33
  inner_radius: -0.1
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
