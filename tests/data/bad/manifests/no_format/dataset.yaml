poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
