format: ringcal-dataset/1
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
  - id: p01
    image: image.png
    scans: [scan.pcd]
