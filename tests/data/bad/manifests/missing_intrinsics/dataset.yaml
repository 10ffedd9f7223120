format: ringcal-dataset/1
camera:
  intrinsics: camera.yaml
poses:
  - id: p01
    image: image.png
    scans: [scan.pcd]
