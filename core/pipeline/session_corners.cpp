// Session: a chessboard target's camera file tested on the poses' own corners, the intrinsics
// refitted on them when the corners reject the file, and what the refit's uncertainty does to the
// transform.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>

#include "common/log.h"
#include "extrinsic/refine.h"
#include "geometry/rotation.h"
#include "pipeline/board_pose.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

namespace {

bool SameIntrinsics(const Intrinsics& a, const Intrinsics& b) {
  return a.lens == b.lens && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy &&
         a.distortion == b.distortion;
}

}  // namespace

void Session::FitBoardsWith(const Intrinsics& k) {
  if (dataset_.target.IsRing() || SameIntrinsics(k, intrinsics_)) return;
  intrinsics_ = k;
  for (PoseState& p : poses_) {
    const ChessboardCameraDetection& b = p.board_camera;
    if (!p.detected || b.corners.empty()) continue;
    TakeCameraBoard(FitChessboardPose(b.corners, b.image_width, b.image_height, k, dataset_.target,
                                      options_.chessboard),
                    &p);
  }
}

std::string Session::TestFileOnCorners() {
  corner_refit_.reset();
  const size_t pattern = ChessboardCornersOnBoard(dataset_.target).size();
  std::vector<std::vector<Eigen::Vector2d>> views;
  Intrinsics start = *given_;
  for (const PoseState& p : poses_) {
    if (!p.detected || !p.load_error.empty() || rejected_.count(p.id) ||
        p.board_camera.corners.size() != pattern)
      continue;
    views.push_back(p.board_camera.corners);
    if (start.image_width == 0) {
      start.image_width = p.board_camera.image_width;
      start.image_height = p.board_camera.image_height;
    }
  }
  corner_refit_ = RefitOnCorners(views, dataset_.target, start, options_.chessboard);
  const CornerRefit& r = *corner_refit_;
  if (!r.usable) {
    LogInfo("the camera file is not tested on the chessboard's corners: " + r.verdict);
    FitBoardsWith(*given_);
    return {};
  }
  const double rms_start = std::sqrt(r.rss_start / (r.residuals / 2));
  const double rms_refit = std::sqrt(r.rss_refit / (r.residuals / 2));
  char text[400];
  if (!r.StartRejected()) {
    std::snprintf(text, sizeof text,
                  "the camera file fits the chessboard's corners in %d images (F %.1f, at most "
                  "%.1f; %.3f px RMS, %.3f px refitted)",
                  r.views, r.statistic, r.limit, rms_start, rms_refit);
    LogInfo(text);
    FitBoardsWith(*given_);
    return {};
  }
  const Intrinsics& k = r.intrinsics;
  std::snprintf(
      text, sizeof text,
      "the camera file's intrinsics do not fit the chessboard's corners in %d images "
      "(F %.0f, at most %.1f; %.3f px RMS against %.3f px refitted): the intrinsics "
      "refitted on them are used, fx %.1f fy %.1f cx %.1f cy %.1f against the file's "
      "%.1f %.1f %.1f %.1f (the file is left as it is; the camera model `given` keeps it)",
      r.views, r.statistic, r.limit, rms_start, rms_refit, k.fx, k.fy, k.cx, k.cy, given_->fx,
      given_->fy, given_->cx, given_->cy);
  FitBoardsWith(k);
  return text;
}

std::optional<Eigen::Matrix<double, 6, 6>> Session::CornerIntrinsicsCovariance(
    const std::vector<extrinsic::PosePair>& used, const Rigid3& T) const {
  // First order along the covariance's principal axes: the intrinsics moved by each axis's
  // 1-sigma either way, every used pose's board fitted again to its corners and the transform
  // refined again from T give that axis's column of dT/dK times its sigma; their outer products
  // sum to J Sigma_K J^T.
  const CornerRefit& r = *corner_refit_;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> axes(r.covariance);
  auto solve_with = [&](const Eigen::VectorXd& step) -> std::optional<Rigid3> {
    Intrinsics K = intrinsics_;
    for (int i = 0; i < step.size(); ++i) K = MovedIntrinsics(K, i, step(i));
    std::vector<extrinsic::PosePair> moved;
    for (const extrinsic::PosePair& pair : used) {
      auto p = std::find_if(poses_.begin(), poses_.end(),
                            [&](const PoseState& s) { return s.id == pair.id; });
      if (p == poses_.end()) return std::nullopt;
      const ChessboardCameraDetection& b = p->board_camera;
      const ChessboardCameraDetection board = FitChessboardPose(
          b.corners, b.image_width, b.image_height, K, dataset_.target, options_.chessboard);
      if (!board.usable) return std::nullopt;
      moved.push_back(BoardPair(*p, board));
    }
    const extrinsic::RefineSummary s = extrinsic::RefineExtrinsic(moved, T, options_.solver.refine);
    if (!s.usable) return std::nullopt;
    return s.T_camera_lidar;
  };
  auto delta = [&](const Rigid3& moved) {
    Eigen::Matrix<double, 6, 1> d;
    d.head<3>() = RotationVectorFromMatrix(T.RotationMatrix().transpose() * moved.RotationMatrix());
    d.tail<3>() = moved.translation() - T.translation();
    return d;
  };
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
  for (int j = 0; j < r.covariance.rows(); ++j) {
    const double sigma = std::sqrt(std::max(0.0, axes.eigenvalues()(j)));
    if (!(sigma > 0)) continue;
    const Eigen::VectorXd step = sigma * axes.eigenvectors().col(j);
    const auto plus = solve_with(step), minus = solve_with(-step);
    if (!plus || !minus) return std::nullopt;
    const Eigen::Matrix<double, 6, 1> column = (delta(*plus) - delta(*minus)) / 2;
    cov += column * column.transpose();
  }
  return cov;
}

}  // namespace ringcal::pipeline
