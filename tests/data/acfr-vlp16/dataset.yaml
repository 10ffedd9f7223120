# The manifest of ../shared/realdata/acfr-vlp16 (a real VLP-16 + fisheye recording of a chessboard
# board; SOURCE.md, LICENSE): put beside a copy of its images/ and pcd/ (or that folder's own
# files) and run `ringcal calibrate` on it.
format: ringcal-dataset/1
target:
  type: chessboard
  inner_corners: [5, 7]
  square: 0.095
  board_width: 0.61
  board_height: 0.85
  pattern_offset: [0, 0]
camera: {intrinsics: camera_info.yaml}
poses:
  - {id: pose1, image: images/pose1.png, scans: [pcd/pose1_full.pcd]}
  - {id: pose2, image: images/pose2.png, scans: [pcd/pose2_full.pcd]}
  - {id: pose3, image: images/pose3.png, scans: [pcd/pose3_full.pcd]}
  - {id: pose4, image: images/pose4.png, scans: [pcd/pose4_full.pcd]}
  - {id: pose5, image: images/pose5.png, scans: [pcd/pose5_full.pcd]}
  - {id: pose6, image: images/pose6.png, scans: [pcd/pose6_full.pcd]}
  - {id: pose7, image: images/pose7.png, scans: [pcd/pose7_full.pcd]}
  - {id: pose8, image: images/pose8.png, scans: [pcd/pose8_full.pcd]}
  - {id: pose9, image: images/pose9.png, scans: [pcd/pose9_full.pcd]}
  - {id: pose10, image: images/pose10.png, scans: [pcd/pose10_full.pcd]}
  - {id: pose11, image: images/pose11.png, scans: [pcd/pose11_full.pcd]}
  - {id: pose12, image: images/pose12.png, scans: [pcd/pose12_full.pcd]}
  - {id: pose13, image: images/pose13.png, scans: [pcd/pose13_full.pcd]}
  - {id: pose14, image: images/pose14.png, scans: [pcd/pose14_full.pcd]}
  - {id: pose15, image: images/pose15.png, scans: [pcd/pose15_full.pcd]}
  - {id: pose16, image: images/pose16.png, scans: [pcd/pose16_full.pcd]}
  - {id: pose17, image: images/pose17.png, scans: [pcd/pose17_full.pcd]}
  - {id: pose18, image: images/pose18.png, scans: [pcd/pose18_full.pcd]}
  - {id: pose19, image: images/pose19.png, scans: [pcd/pose19_full.pcd]}
  - {id: pose20, image: images/pose20.png, scans: [pcd/pose20_full.pcd]}
