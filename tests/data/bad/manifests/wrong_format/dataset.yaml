format: ringcal-dataset/9
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
