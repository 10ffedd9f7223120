// The camera side of a chessboard target: the pattern's inner corners in the image (OpenCV's
// findChessboardCornersSB, sub-pixel), the board's pose by PnP through the lens model (pinhole or
// fisheye), refined on the corners' pixel residuals, and its covariance from those residuals.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "camera/intrinsics.h"
#include "common/verdict.h"
#include "domain/target.h"
#include "geometry/rigid3.h"

namespace ringcal {

struct ChessboardPoseOptions {
  // Corners further than this off the fitted board: the pose is refused (a corner found on the
  // wrong square, a bent board, or intrinsics that are not the camera's).
  double max_rms_px = 2.0;
  // Corner noise never taken below this (px): findChessboardCornersSB's corners are good to about
  // a tenth of a pixel on sharp images, and a residual below that says nothing more.
  double min_sigma_px = 0.05;
  bool Check(std::string* why) const;
};

// The board's frame: origin at the board's centre, x along board_width, y along board_height,
// z its normal (x cross y). The pattern's centre lies at pattern_offset in it.
struct ChessboardCameraDetection : Verdict {  // verdict: "ok", or why the pose cannot be used
  std::vector<Eigen::Vector2d> corners;  // image pixels, rows of inner_corners[0] along the width
  Rigid3 T_camera_board;
  // Of the board pose, over [rotation vector of a right perturbation (rad), translation (m)].
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double rms_px = 0;                                 // corners about the fitted board
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the board's centre, camera frame
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, toward the camera
  std::array<Eigen::Vector3d, 4> outline{};          // the board's corners, camera frame, in turn
  int image_width = 0, image_height = 0;
};

// The inner corners' positions in the board frame, row by row as findChessboardCornersSB lists
// them.
std::vector<Eigen::Vector3d> ChessboardCornersOnBoard(const TargetSpec& target);

// The corners' pixel residuals (2 per corner: projected minus found) of the board's points
// `board` under the board pose T through the lens model k.
Eigen::VectorXd CornerResiduals(const Intrinsics& k, const std::vector<Eigen::Vector3d>& board,
                                const std::vector<Eigen::Vector2d>& pixels, const Rigid3& T);

// d(CornerResiduals)/d(perturbation) of the board pose, the perturbation a right one [w, t]:
// R exp([w]x), t + dt (rad, m), as the board pose's covariance is over.
Eigen::MatrixXd CornerPoseJacobian(const Intrinsics& k, const std::vector<Eigen::Vector3d>& board,
                                   const std::vector<Eigen::Vector2d>& pixels, const Rigid3& T);

// The board's four corners in the board frame, in turn around it.
std::array<Eigen::Vector3d, 4> BoardOutline(const TargetSpec& target);

ChessboardCameraDetection DetectChessboardPose(const cv::Mat& gray, const Intrinsics& intrinsics,
                                               const TargetSpec& target,
                                               const ChessboardPoseOptions& options = {});

// DetectChessboardPose's second half: the board's pose from its corners already found, through
// the lens model k (for the same corners under other intrinsics: camera/corner_calibration.h).
ChessboardCameraDetection FitChessboardPose(const std::vector<Eigen::Vector2d>& corners,
                                            int image_width, int image_height, const Intrinsics& k,
                                            const TargetSpec& target,
                                            const ChessboardPoseOptions& options = {});

}  // namespace ringcal
