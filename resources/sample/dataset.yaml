format: ringcal-dataset/1
target:
  outer_radius: 0.33
  inner_radius: 0.23
  board_width: 1
  board_height: 1
camera:
  intrinsics: camera.yaml
  image_width: 640
  image_height: 480
lidar:
  layers: 4
poses:
  - id: "p01"
    image: p01/image.png
    scans: [p01/scan_000.pcd, p01/scan_001.pcd, p01/scan_002.pcd, p01/scan_003.pcd, p01/scan_004.pcd]
  - id: "p02"
    image: p02/image.png
    scans: [p02/scan_000.pcd, p02/scan_001.pcd, p02/scan_002.pcd, p02/scan_003.pcd, p02/scan_004.pcd]
  - id: "p03"
    image: p03/image.png
    scans: [p03/scan_000.pcd, p03/scan_001.pcd, p03/scan_002.pcd, p03/scan_003.pcd, p03/scan_004.pcd]
  - id: "p04"
    image: p04/image.png
    scans: [p04/scan_000.pcd, p04/scan_001.pcd, p04/scan_002.pcd, p04/scan_003.pcd, p04/scan_004.pcd]
  - id: "p05"
    image: p05/image.png
    scans: [p05/scan_000.pcd, p05/scan_001.pcd, p05/scan_002.pcd, p05/scan_003.pcd, p05/scan_004.pcd]
  - id: "p06"
    image: p06/image.png
    scans: [p06/scan_000.pcd, p06/scan_001.pcd, p06/scan_002.pcd, p06/scan_003.pcd, p06/scan_004.pcd]
  - id: "p07"
    image: p07/image.png
    scans: [p07/scan_000.pcd, p07/scan_001.pcd, p07/scan_002.pcd, p07/scan_003.pcd, p07/scan_004.pcd]
  - id: "p08"
    image: p08/image.png
    scans: [p08/scan_000.pcd, p08/scan_001.pcd, p08/scan_002.pcd, p08/scan_003.pcd, p08/scan_004.pcd]
