format: ringcal-dataset/1
poses:
  - id: p01
    image: /etc/hostname
    scans: [scan.pcd]
