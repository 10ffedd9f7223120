// The camera's intrinsics against the chessboard's own corners. A camera file may no longer be the
// camera's (refocused, remounted, calibrated at another temperature or on another board): the
// poses' corners are a camera calibration of their own (Zhang's, through OpenCV, started from the
// file), and a likelihood-ratio test says whether the file's intrinsics fit the corners as well as
// the refitted ones do, given the corners' own noise.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "camera/chessboard_pose.h"
#include "camera/intrinsics.h"
#include "common/verdict.h"
#include "domain/target.h"

namespace ringcal {

// The test's false-alarm rate: a file that is the camera's is refitted once in 1000 datasets.
constexpr double kIntrinsicsTestLevel = 1e-3;
// Views a refit needs: OpenCV's calibration takes 3 at least; one more leaves the eight
// parameters of a fisheye (or a pinhole with its distortion) a view's 6 to spare.
constexpr int kMinRefitViews = 4;

struct CornerRefit : Verdict {  // verdict: unless usable, why the corners could not test it
  Intrinsics intrinsics;        // refitted: the start's lens model and distortion terms
  // Over fx, fy, cx, cy (px) and then the distortion coefficients refitted, in their order.
  Eigen::MatrixXd covariance;
  int views = 0;
  int residuals = 0;   // 2 per corner
  int parameters = 0;  // intrinsics refitted
  // px^2: the corners' squared residuals summed over the views, each view's board pose fitted
  // under the start's intrinsics and under the refitted ones.
  double rss_start = 0, rss_refit = 0;
  // ((rss_start - rss_refit) / parameters) / (rss_refit / degrees of freedom left): F-distributed
  // with (parameters, dof) when the start is the camera's and the corners' noise is Gaussian.
  double statistic = 0;
  double limit = 0;  // its quantile at kIntrinsicsTestLevel
  bool StartRejected() const { return usable && statistic > limit; }
};

// Refits `start` on every view's corners (each view the pattern's full set, as
// ChessboardCornersOnBoard lists them) and tests it. A pinhole refits the distortion terms the
// start has (none, k1 k2 p1 p2, or those and k3); a fisheye its k1..k4 (none if it has none).
CornerRefit RefitOnCorners(const std::vector<std::vector<Eigen::Vector2d>>& views,
                           const TargetSpec& target, const Intrinsics& start,
                           const ChessboardPoseOptions& options = {});

// The intrinsics with their j-th refitted parameter (fx, fy, cx, cy, then distortion) moved by
// `step`.
Intrinsics MovedIntrinsics(const Intrinsics& k, int j, double step);

}  // namespace ringcal
