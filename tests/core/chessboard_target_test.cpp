// The chessboard target: its manifest keys, the camera's board pose through both lens models,
// and the solver on board features (planes and edges) with a known transform.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "camera/chessboard_pose.h"
#include "camera/projection.h"
#include "common/status.h"
#include "extrinsic/calibrate.h"
#include "extrinsic/matches.h"
#include "geometry/rotation.h"
#include "io/dataset.h"
#include "pipeline/summary_text.h"
#include "test_util.h"

namespace ringcal {
namespace {

constexpr double kDeg = M_PI / 180;

const char* kBoard = R"(format: ringcal-dataset/1
target:
  type: chessboard
  inner_corners: [5, 7]
  square: 0.095
  board_width: 0.61
  board_height: 0.85
poses:
  - {id: p1, image: p1.png, scans: [p1.pcd]}
)";

Status ManifestStatus(const std::string& from, const std::string& to) {
  test::TempDir dir;
  std::string text = kBoard;
  text.replace(text.find(from), from.size(), to);
  test::WriteText(dir / "dataset.yaml", text);
  test::WriteText(dir / "p1.png", "x");
  test::WriteText(dir / "p1.pcd", "x");
  return ReadDatasetManifest(dir.path()).status();
}

std::string ManifestError(const std::string& from, const std::string& to) {
  return ManifestStatus(from, to).message();
}

TEST(ChessboardTarget, ManifestReadsAndWritesTheKeys) {
  test::TempDir dir;
  test::WriteText(dir / "dataset.yaml", kBoard);
  test::WriteText(dir / "p1.png", "x");
  test::WriteText(dir / "p1.pcd", "x");
  auto d = ReadDatasetManifest(dir.path());
  ASSERT_TRUE(d.ok()) << d.message();
  EXPECT_EQ(d->target.type, TargetType::kChessboard);
  EXPECT_EQ(d->target.chessboard.inner_corners[0], 5);
  EXPECT_EQ(d->target.chessboard.inner_corners[1], 7);
  EXPECT_DOUBLE_EQ(d->target.chessboard.square, 0.095);
  ASSERT_TRUE(WriteDatasetManifest(*d, dir / "dataset.yaml").ok());
  auto again = ReadDatasetManifest(dir.path());
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_EQ(again->target.type, TargetType::kChessboard);
  EXPECT_DOUBLE_EQ(*again->target.board_height, 0.85);
}

TEST(ChessboardTarget, BadKeysAreRefusedNamingTheKey) {
  EXPECT_NE(ManifestError("[5, 7]", "[1, 7]").find("target.inner_corners"), std::string::npos);
  EXPECT_NE(ManifestError("[5, 7]", "[5.5, 7]").find("target.inner_corners"), std::string::npos);
  EXPECT_NE(ManifestError("[5, 7]", "[5]").find("target.inner_corners"), std::string::npos);
  EXPECT_NE(ManifestError("square: 0.095", "square: 0").find("target.square"), std::string::npos);
  EXPECT_NE(ManifestError("square: 0.095", "square: -1").find("target.square"), std::string::npos);
  // A pattern wider than the board: the key it does not fit.
  const Status wide = ManifestStatus("square: 0.095", "square: 0.2");
  EXPECT_EQ(wide.code(), StatusCode::kBadValue) << wide.message();
  EXPECT_NE(wide.message().find("target.board_width"), std::string::npos) << wide.message();
  EXPECT_NE(ManifestError("  board_height: 0.85\n", "").find("target.board_height"),
            std::string::npos);
  EXPECT_NE(ManifestError("type: chessboard", "type: checkers").find("target.type"),
            std::string::npos);
  EXPECT_NE(ManifestError("square: 0.095", "square: 0.095\n  pattern_offset: [0.01, 0]")
                .find("target.pattern_offset"),
            std::string::npos);
  EXPECT_NE(ManifestError("[5, 7]", "[5, 5]").find("target.inner_corners"), std::string::npos);
  EXPECT_EQ(ManifestError("board_width: 0.61", "board_width: 0.61"), "");
}

// A chessboard drawn through the lens: every square's outline (edges cut into 16 pieces, so a
// fisheye bends them) projected and filled, on a grey board with a white margin.
cv::Mat RenderBoard(const Intrinsics& k, const TargetSpec& t, const Rigid3& T_camera_board) {
  cv::Mat image(k.image_height, k.image_width, CV_8UC1, cv::Scalar(40));
  auto polygon = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, int colour) {
    std::vector<Eigen::Vector3d> ring;
    const Eigen::Vector3d c[4] = {a, {b.x(), a.y(), 0}, b, {a.x(), b.y(), 0}};
    for (int side = 0; side < 4; ++side)
      for (int s = 0; s < 16; ++s)
        ring.push_back(T_camera_board * (c[side] + (c[(side + 1) % 4] - c[side]) * s / 16.0));
    std::vector<cv::Point> px;
    for (const Eigen::Vector2d& p : ProjectPoints(k, ring))
      px.emplace_back(static_cast<int>(std::lround(p.x() * 16)),
                      static_cast<int>(std::lround(p.y() * 16)));
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{px}, cv::Scalar(colour), cv::LINE_AA,
                 4);
  };
  const double w = *t.board_width / 2, h = *t.board_height / 2;
  polygon({-w, -h, 0}, {w, h, 0}, 230);
  const ChessboardSpec& c = t.chessboard;
  for (int row = 0; row <= c.inner_corners[1]; ++row)
    for (int col = 0; col <= c.inner_corners[0]; ++col) {
      if ((row + col) % 2) continue;
      const Eigen::Vector3d a((col - (c.inner_corners[0] + 1) / 2.0) * c.square,
                              (row - (c.inner_corners[1] + 1) / 2.0) * c.square, 0);
      polygon(a, a + Eigen::Vector3d(c.square, c.square, 0), 20);
    }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.8);
  return image;
}

TargetSpec Board() {
  TargetSpec t;
  t.type = TargetType::kChessboard;
  t.chessboard.inner_corners = {5, 7};
  t.chessboard.square = 0.095;
  t.board_width = 0.61;
  t.board_height = 0.85;
  return t;
}

TEST(ChessboardTarget, CameraFindsTheBoardPoseThroughBothLenses) {
  Intrinsics pinhole;
  pinhole.fx = pinhole.fy = 900;
  pinhole.cx = 640;
  pinhole.cy = 400;
  pinhole.distortion = {-0.1, 0.02, 0, 0, 0};
  pinhole.image_width = 1280;
  pinhole.image_height = 800;
  Intrinsics fisheye = pinhole;
  fisheye.lens = LensModel::kFisheye;
  fisheye.fx = fisheye.fy = 500;
  fisheye.distortion = {0.05, -0.01, 0.002, 0};
  const TargetSpec t = Board();
  // Turned 45 deg in its plane (a diamond), yawed and pitched, 2 m ahead and off the axis.
  const Rigid3 T(
      Eigen::Matrix3d(RotationY(25 * kDeg) * RotationX(-15 * kDeg) * RotationZ(45 * kDeg)),
      Eigen::Vector3d(0.3, -0.1, 2.0));
  for (const Intrinsics& k : {pinhole, fisheye}) {
    const ChessboardCameraDetection d = DetectChessboardPose(RenderBoard(k, t, T), k, t);
    ASSERT_TRUE(d.usable) << d.verdict;
    EXPECT_LT(d.rms_px, 0.5);
    EXPECT_LT((d.centre - T.translation()).norm(), 0.01);
    // The pattern's 180 deg symmetry may turn the board frame about its normal; the normal and
    // the outline do not depend on it.
    EXPECT_LT(std::acos(std::min(1.0, std::abs(d.normal.dot(T.RotationMatrix().col(2))))),
              0.5 * kDeg);
    const std::array<Eigen::Vector3d, 4> outline = BoardOutline(t);
    for (const Eigen::Vector3d& corner : outline) {
      double nearest = INFINITY;
      for (const Eigen::Vector3d& seen : d.outline)
        nearest = std::min(nearest, (seen - T * corner).norm());
      EXPECT_LT(nearest, 0.01);
    }
    // A 1-sigma that says something: positive, and below a centimetre at 2 m.
    EXPECT_GT(d.covariance(5, 5), 0);
    EXPECT_LT(std::sqrt(d.covariance(5, 5)), 0.01);
  }
}

TEST(ChessboardTarget, NoBoardInTheImageIsAVerdict) {
  Intrinsics k;
  k.fx = k.fy = 500;
  k.cx = 320;
  k.cy = 240;
  k.image_width = 640;
  k.image_height = 480;
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  const ChessboardCameraDetection d = DetectChessboardPose(blank, k, Board());
  EXPECT_FALSE(d.usable);
  EXPECT_EQ(d.code, ReasonCode::kNoTarget) << d.verdict;
  // The pattern looked for, named for the user.
  EXPECT_NE(d.verdict.find("5 x 7"), std::string::npos) << d.verdict;
}

// Board features of poses around a lidar, seen through T: the lidar's points on the board and its
// layers' edge points (noisy; `spread` rad times the board's range outside it, as a beam's spot
// puts them), the camera's plane and outline (exact).
std::vector<extrinsic::PosePair> BoardPoses(const Rigid3& T, int n, std::mt19937_64& rng,
                                            double spread = 0) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 1);
  std::vector<extrinsic::PosePair> poses;
  const double hw = 0.305, hh = 0.425;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d c(2.5 + u(rng), 1.0 * u(rng), 0.3 * u(rng));
    const Eigen::Matrix3d turn = RotationZ(M_PI + std::atan2(c.y(), c.x()) + 30 * kDeg * u(rng)) *
                                 RotationY(M_PI / 2 + 20 * kDeg * u(rng)) *
                                 RotationZ(45 * kDeg + 10 * kDeg * u(rng));
    const Rigid3 T_lidar_board(turn, c);
    const double grow = spread * c.norm();
    extrinsic::Feature lidar, camera;
    lidar.id = camera.id = "board";
    for (double x = -hw; x <= hw; x += 0.05)
      for (double y = -hh; y <= hh; y += 0.05)
        lidar.surface.push_back(T_lidar_board * Eigen::Vector3d(x, y, 0.01 * g(rng)));
    for (double y = -0.38; y <= 0.38; y += 0.07) {  // a layer every 7 cm: its two ends
      for (double side : {-1.0, 1.0})
        lidar.edges.push_back(T_lidar_board * Eigen::Vector3d(side * (hw + grow) + 0.003 * g(rng),
                                                              y, 0.003 * g(rng)));
    }
    for (double x = -0.28; x <= 0.28; x += 0.07)  // and some across the top and bottom
      for (double side : {-1.0, 1.0})
        lidar.edges.push_back(T_lidar_board * Eigen::Vector3d(x,
                                                              side * (hh + grow) + 0.003 * g(rng),
                                                              0.003 * g(rng)));
    lidar.centre = T_lidar_board.translation();
    lidar.normal = -turn.col(2);
    const Rigid3 T_camera_board = T * T_lidar_board;
    camera.centre = T_camera_board.translation();
    camera.normal = T.rotation() * lidar.normal;
    const Eigen::Vector3d corner[4] = {{-hw, -hh, 0}, {hw, -hh, 0}, {hw, hh, 0}, {-hw, hh, 0}};
    for (int k = 0; k < 4; ++k)
      camera.outline.push_back({T_camera_board * corner[k], T_camera_board * corner[(k + 1) % 4]});
    poses.push_back(extrinsic::PairFeatures({"b" + std::to_string(i), {lidar}, {camera}}));
  }
  return poses;
}

TEST(ChessboardTarget, SolverRecoversTheTransformFromPlanesAndEdges) {
  std::mt19937_64 rng(7);
  const Rigid3 truth(Eigen::Matrix3d(RotationX(-90 * kDeg) * RotationY(88 * kDeg)),
                     Eigen::Vector3d(0.02, -0.15, -0.09));
  const auto poses = BoardPoses(truth, 10, rng);
  const extrinsic::CalibrateSummary s = extrinsic::Calibrate(poses);
  ASSERT_EQ(s.outcome, extrinsic::CalibrateSummary::Outcome::kOk) << s.message;
  EXPECT_LT(TranslationDistance(s.T_camera_lidar, truth), 0.003);
  EXPECT_LT(RotationDistance(s.T_camera_lidar, truth), 0.1 * kDeg);
  for (const auto& v : s.poses) EXPECT_TRUE(v.used) << v.id << ": " << v.reason;
  ASSERT_TRUE(s.covariance.has_value());
  const double sigma_t = std::sqrt(s.covariance->bottomRightCorner<3, 3>().trace());
  EXPECT_GT(sigma_t, 1e-5);
  EXPECT_LT(sigma_t, 0.01);
}

// The lidar sees the board larger all round by 2.5 mrad of its range (its beam's spot, 6 mm at
// 2.5 m): the solver takes one such angle for every edge, says what it is, and the transform
// stays as good.
TEST(ChessboardTarget, EdgesSeenLargerByTheBeamsSpotDoNotBiasTheSolve) {
  std::mt19937_64 rng(7);
  const Rigid3 truth(Eigen::Matrix3d(RotationX(-90 * kDeg) * RotationY(88 * kDeg)),
                     Eigen::Vector3d(0.02, -0.15, -0.09));
  const auto poses = BoardPoses(truth, 10, rng, 0.0025);
  const extrinsic::CalibrateSummary s = extrinsic::Calibrate(poses);
  ASSERT_EQ(s.outcome, extrinsic::CalibrateSummary::Outcome::kOk) << s.message;
  EXPECT_LT(TranslationDistance(s.T_camera_lidar, truth), 0.003);
  EXPECT_LT(RotationDistance(s.T_camera_lidar, truth), 0.1 * kDeg);
  EXPECT_NEAR(extrinsic::EdgeOffset(poses, s.T_camera_lidar), 0.0025, 0.0006);
  ASSERT_TRUE(s.edge_offset.has_value());  // and the summary says so
  EXPECT_NEAR(*s.edge_offset, 0.0025, 0.0006);
  CalibrationResult r;
  r.T_camera_lidar = s.T_camera_lidar;
  EXPECT_NE(pipeline::FormatSummary(s, r).find("edges: lidar 2."), std::string::npos)
      << pipeline::FormatSummary(s, r);
  EXPECT_NEAR(extrinsic::EdgeOffset(BoardPoses(truth, 10, rng), truth), 0.0, 0.0006);
}

}  // namespace
}  // namespace ringcal
