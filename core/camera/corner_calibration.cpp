#include "camera/corner_calibration.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "camera/chessboard.h"
#include "camera/projection.h"

namespace ringcal {

namespace {

// Central-difference steps of the intrinsics' Jacobian: px for the focal lengths and the principal
// point, unitless for the distortion terms (the residuals are linear in these to far below the
// corners' noise).
constexpr double kPixelStep = 1e-3, kDistortionStep = 1e-6;

// How many distortion terms a refit frees: those the start has, where OpenCV's calibration can
// free them alone (a pinhole's k1 k2 p1 p2 [k3]; a fisheye's k1..k4); -1 when it cannot.
int FreedDistortion(const Intrinsics& k) {
  const size_t n = k.distortion.size();
  if (k.lens == LensModel::kFisheye) return n == 0 || n == 4 ? static_cast<int>(n) : -1;
  return n == 0 || n == 4 || n == 5 ? static_cast<int>(n) : -1;
}

// OpenCV's calibration from the start; false with *why when it fails.
bool CalibrateWithOpenCv(const std::vector<std::vector<Eigen::Vector2d>>& views,
                         const std::vector<Eigen::Vector3d>& board, const Intrinsics& start,
                         int freed, Intrinsics* out, std::string* why) {
  std::vector<std::vector<cv::Point3d>> object(views.size());
  std::vector<std::vector<cv::Point2d>> image(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    for (const Eigen::Vector3d& p : board) object[v].emplace_back(p.x(), p.y(), p.z());
    for (const Eigen::Vector2d& p : views[v]) image[v].emplace_back(p.x(), p.y());
  }
  cv::Mat K = (cv::Mat_<double>(3, 3) << start.fx, 0, start.cx, 0, start.fy, start.cy, 0, 0, 1);
  const bool fisheye = start.lens == LensModel::kFisheye;
  cv::Mat D = cv::Mat::zeros(1, fisheye ? 4 : 5, CV_64F);
  for (size_t i = 0; i < start.distortion.size() && i < static_cast<size_t>(D.cols); ++i)
    D.at<double>(0, static_cast<int>(i)) = start.distortion[i];
  const cv::Size size(start.image_width, start.image_height);
  std::vector<cv::Mat> rvecs, tvecs;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                              kCalibrationIterations, kCalibrationEpsilon);
  try {
    if (fisheye) {
      int flags = cv::fisheye::CALIB_USE_INTRINSIC_GUESS | cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC |
                  cv::fisheye::CALIB_FIX_SKEW;
      if (freed == 0)
        flags |= cv::fisheye::CALIB_FIX_K1 | cv::fisheye::CALIB_FIX_K2 | cv::fisheye::CALIB_FIX_K3 |
                 cv::fisheye::CALIB_FIX_K4;
      cv::fisheye::calibrate(object, image, size, K, D, rvecs, tvecs, flags, stop);
    } else {
      // calibrateCamera takes single-precision points only (1e-4 px at 2000 px, far below the
      // corners' noise).
      std::vector<std::vector<cv::Point3f>> object_f(views.size());
      std::vector<std::vector<cv::Point2f>> image_f(views.size());
      for (size_t v = 0; v < views.size(); ++v) {
        for (const cv::Point3d& p : object[v]) object_f[v].emplace_back(p);
        for (const cv::Point2d& p : image[v]) image_f[v].emplace_back(p);
      }
      int flags = cv::CALIB_USE_INTRINSIC_GUESS;
      if (freed == 0)
        flags |=
            cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
      if (freed == 4) flags |= cv::CALIB_FIX_K3;
      cv::calibrateCamera(object_f, image_f, size, K, D, rvecs, tvecs, flags, stop);
    }
  } catch (const cv::Exception& e) {
    *why = "OpenCV's calibration on the corners failed: " + e.msg;
    return false;
  }
  *out = start;
  out->fx = K.at<double>(0, 0);
  out->fy = K.at<double>(1, 1);
  out->cx = K.at<double>(0, 2);
  out->cy = K.at<double>(1, 2);
  for (size_t i = 0; i < out->distortion.size(); ++i)
    out->distortion[i] = D.at<double>(0, static_cast<int>(i));
  if (!out->Check(why)) {
    *why = "the corners' calibration gave unusable intrinsics: " + *why;
    return false;
  }
  return true;
}

}  // namespace

Intrinsics MovedIntrinsics(const Intrinsics& k, int j, double step) {
  Intrinsics m = k;
  double* values[] = {&m.fx, &m.fy, &m.cx, &m.cy};
  if (j < 4)
    *values[j] += step;
  else
    m.distortion[static_cast<size_t>(j - 4)] += step;
  return m;
}

CornerRefit RefitOnCorners(const std::vector<std::vector<Eigen::Vector2d>>& views,
                           const TargetSpec& target, const Intrinsics& start,
                           const ChessboardPoseOptions& options) {
  CornerRefit out;
  out.views = static_cast<int>(views.size());
  const std::vector<Eigen::Vector3d> board = ChessboardCornersOnBoard(target);
  const int freed = FreedDistortion(start);
  if (freed < 0) {
    out.verdict = "the intrinsics' distortion terms are not ones a chessboard calibration refits";
    out.code = ReasonCode::kUnsupported;
    return out;
  }
  if (out.views < kMinRefitViews) {
    out.verdict = "the chessboard was found in " + std::to_string(out.views) + " images, " +
                  std::to_string(kMinRefitViews) + " are needed";
    out.code = ReasonCode::kTooFewPoses;
    return out;
  }
  for (const auto& v : views)
    if (v.size() != board.size()) {
      out.verdict = "a view does not hold the pattern's corners";
      out.code = ReasonCode::kPoorFit;
      return out;
    }
  if (!CalibrateWithOpenCv(views, board, start, freed, &out.intrinsics, &out.verdict)) {
    out.code = ReasonCode::kNotConverged;
    return out;
  }

  // Both sums from the session's own pose fit (every view's board pose free), so that they differ
  // only by the intrinsics.
  ChessboardPoseOptions any = options;
  any.max_rms_px = INFINITY;
  std::vector<Rigid3> poses;
  for (const auto& v : views) {
    const auto given =
        FitChessboardPose(v, start.image_width, start.image_height, start, target, any);
    const auto refit =
        FitChessboardPose(v, start.image_width, start.image_height, out.intrinsics, target, any);
    if (!given.usable || !refit.usable) {
      out.verdict = "a board pose could not be fitted to its corners: " +
                    (given.usable ? refit.verdict : given.verdict);
      out.code = ReasonCode::kPoorFit;
      return out;
    }
    const double n = static_cast<double>(v.size());
    out.rss_start += given.rms_px * given.rms_px * n;
    out.rss_refit += refit.rms_px * refit.rms_px * n;
    out.residuals += 2 * static_cast<int>(v.size());
    poses.push_back(refit.T_camera_board);
  }
  out.parameters = 4 + freed;
  const int p = out.parameters;
  const int dof = out.residuals - p - 6 * out.views;
  if (dof <= 0) {
    out.verdict = "the corners leave no degrees of freedom for their noise";
    out.code = ReasonCode::kTooFewPoses;
    return out;
  }

  // The intrinsics' covariance: the normal matrix over intrinsics and every view's pose, the
  // poses eliminated (Schur complement), at the refit's residual variance.
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(p, p);
  for (size_t v = 0; v < views.size(); ++v) {
    const size_t m = 2 * views[v].size();
    Eigen::MatrixXd A(m, p);
    const Eigen::MatrixXd B = CornerPoseJacobian(out.intrinsics, board, views[v], poses[v]);
    for (int j = 0; j < p; ++j) {
      const double h = j < 4 ? kPixelStep : kDistortionStep;
      A.col(j) =
          (CornerResiduals(MovedIntrinsics(out.intrinsics, j, h), board, views[v], poses[v]) -
           CornerResiduals(MovedIntrinsics(out.intrinsics, j, -h), board, views[v], poses[v])) /
          (2 * h);
    }
    const Eigen::Matrix<double, 6, 6> BtB = B.transpose() * B;
    const Eigen::MatrixXd BtA = B.transpose() * A;
    S += A.transpose() * A - BtA.transpose() * BtB.ldlt().solve(BtA);
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(S);
  if (!lu.isInvertible()) {
    out.verdict = "the views' corners do not fix the intrinsics (boards all alike in pose)";
    out.code = ReasonCode::kDegenerate;
    return out;
  }
  const double sigma2 = out.rss_refit / dof;
  out.covariance = sigma2 * lu.inverse();
  out.statistic = (out.rss_start - out.rss_refit) / p / sigma2;
  out.limit = boost::math::quantile(
      boost::math::complement(boost::math::fisher_f(p, dof), kIntrinsicsTestLevel));
  out.usable = true;
  out.code = ReasonCode::kOk;
  return out;
}

}  // namespace ringcal
