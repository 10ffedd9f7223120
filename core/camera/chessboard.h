// Camera intrinsics from chessboard images (Zhang's method, through OpenCV; cv::fisheye's for a
// fisheye lens), as the paper took the principal point from it (V.B).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "camera/intrinsics.h"
#include "common/status.h"

namespace ringcal {

struct ChessboardOptions {
  int columns = 9, rows = 6;        // inner corners
  double square = 0.025;            // m
  bool fix_aspect_ratio = false;    // fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO)
  int distortion_coefficients = 5;  // a pinhole's; a fisheye always has its k1..k4
  // kFisheye: cv::fisheye::calibrate (its equidistant model, k1..k4, no skew).
  LensModel lens = LensModel::kPinhole;
  bool Check(std::string* why) const;
};

struct ChessboardCalibration {
  Intrinsics intrinsics;
  double rms_px = 0;                       // reprojection error
  std::vector<std::string> used, skipped;  // image files, skipped with the reason
};

// OpenCV's half window for cornerSubPix (11 px), shrunk on small squares: the window must not
// reach the next corner, where it pulls the corner off (2/5 of the nearest neighbour's distance,
// along a row or a column of `columns` corners).
int SubPixelHalfWindow(const std::vector<cv::Point2f>& corners, int columns);

// OpenCV's camera calibration from corners stops at a change below kCalibrationEpsilon (far below
// the corners' noise) or after kCalibrationIterations.
constexpr int kCalibrationIterations = 100;
constexpr double kCalibrationEpsilon = 1e-10;

StatusOr<ChessboardCalibration> CalibrateFromChessboards(
    const std::vector<std::filesystem::path>& images, const ChessboardOptions& options);

}  // namespace ringcal
