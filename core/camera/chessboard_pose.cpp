#include "camera/chessboard_pose.h"

#include "common/option_check.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "camera/chessboard.h"
#include "camera/projection.h"
#include "geometry/rotation.h"

namespace ringcal {

std::vector<Eigen::Vector3d> ChessboardCornersOnBoard(const TargetSpec& t) {
  const ChessboardSpec& c = t.chessboard;
  std::vector<Eigen::Vector3d> points;
  for (int row = 0; row < c.inner_corners[1]; ++row)
    for (int col = 0; col < c.inner_corners[0]; ++col)
      points.emplace_back(c.pattern_offset[0] + (col - (c.inner_corners[0] - 1) / 2.0) * c.square,
                          c.pattern_offset[1] + (row - (c.inner_corners[1] - 1) / 2.0) * c.square,
                          0.0);
  return points;
}

std::array<Eigen::Vector3d, 4> BoardOutline(const TargetSpec& t) {
  const double w = t.board_width.value_or(0) / 2, h = t.board_height.value_or(0) / 2;
  return {Eigen::Vector3d(-w, -h, 0), Eigen::Vector3d(w, -h, 0), Eigen::Vector3d(w, h, 0),
          Eigen::Vector3d(-w, h, 0)};
}

bool ChessboardPoseOptions::Check(std::string* why) const {
  return OptionAbove(why, "max_rms_px", max_rms_px, 0) &&
         OptionAbove(why, "min_sigma_px", min_sigma_px, 0);
}

Eigen::VectorXd CornerResiduals(const Intrinsics& k, const std::vector<Eigen::Vector3d>& board,
                                const std::vector<Eigen::Vector2d>& pixels, const Rigid3& T) {
  std::vector<Eigen::Vector3d> in_camera;
  for (const Eigen::Vector3d& p : board) in_camera.push_back(T * p);
  const std::vector<Eigen::Vector2d> projected = ProjectPoints(k, in_camera);
  Eigen::VectorXd r(2 * pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) r.segment<2>(2 * i) = projected[i] - pixels[i];
  return r;
}

namespace {

// cornerSubPix on the target's corners stops at a step below kSubPixelEpsilonPx or after
// kSubPixelIterations steps: finer than for `ringcal intrinsics` (chessboard.cpp), as the board
// pose is fitted to these corners.
constexpr int kSubPixelIterations = 40;
constexpr double kSubPixelEpsilonPx = 0.001;
// The board pose's Gauss-Newton from PnP's start: at most kPoseIterations steps, until a step
// (rad and m together) below kPoseStepTolerance.
constexpr int kPoseIterations = 10;
constexpr double kPoseStepTolerance = 1e-10;

// Images wider than this are searched at half size first: findChessboardCornersSB costs some
// 0.5 s on a 2-megapixel image and 0.07 s at half size, where it finds as many boards (20 of 20
// on the ACFR recording, against 20 of 20 at full size).
constexpr int kHalfSizeAbove = 1200;  // px, image width

// The corners of `pattern` in the image: found (at half size on large images, with the image's
// contrast normalised and the exhaustive search), then refined at full size by cornerSubPix, its
// window SubPixelHalfWindow's.
bool FindCorners(const cv::Mat& gray, const cv::Size& pattern, std::vector<cv::Point2f>* corners) {
  const int flags = cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE;
  bool found = false;
  if (gray.cols > kHalfSizeAbove) {
    cv::Mat half;
    cv::resize(gray, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
    found = cv::findChessboardCornersSB(half, pattern, *corners, flags);
    // A half-size pixel's centre (x, y) is the full image's (2x + 0.5, 2y + 0.5).
    for (cv::Point2f& c : *corners) c = cv::Point2f(2 * c.x + 0.5f, 2 * c.y + 0.5f);
  } else
    found = cv::findChessboardCornersSB(gray, pattern, *corners, flags);
  // At full size without flags (found 20 of 20 real boards, where normalising lost one).
  if (!found) found = cv::findChessboardCornersSB(gray, pattern, *corners, 0);
  if (!found) return false;
  const int half_window = SubPixelHalfWindow(*corners, pattern.width);
  cv::cornerSubPix(gray, *corners, cv::Size(half_window, half_window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT,
                                    kSubPixelIterations, kSubPixelEpsilonPx));
  return true;
}

// T moved by a right perturbation [w, t]: R exp([w]x), t + dt.
Rigid3 Perturbed(const Rigid3& T, const Eigen::Matrix<double, 6, 1>& d) {
  return Rigid3(Eigen::Matrix3d(T.RotationMatrix() * MatrixFromRotationVector(d.head<3>())),
                Eigen::Vector3d(T.translation() + d.tail<3>()));
}

}  // namespace

// By central differences: ProjectPoints is not templated, and six parameters over a few dozen
// corners cost nothing.
Eigen::MatrixXd CornerPoseJacobian(const Intrinsics& k, const std::vector<Eigen::Vector3d>& board,
                                   const std::vector<Eigen::Vector2d>& pixels, const Rigid3& T) {
  constexpr double kStep[2] = {1e-6, 1e-6};  // rad, m
  Eigen::MatrixXd J(2 * pixels.size(), 6);
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
    const double h = kStep[j / 3];
    d(j) = h;
    J.col(j) = (CornerResiduals(k, board, pixels, Perturbed(T, d)) -
                CornerResiduals(k, board, pixels, Perturbed(T, -d))) /
               (2 * h);
  }
  return J;
}

ChessboardCameraDetection DetectChessboardPose(const cv::Mat& gray, const Intrinsics& k,
                                               const TargetSpec& target,
                                               const ChessboardPoseOptions& o) {
  ChessboardCameraDetection d;
  d.image_width = gray.cols;
  d.image_height = gray.rows;
  const ChessboardSpec& spec = target.chessboard;
  const cv::Size pattern(spec.inner_corners[0], spec.inner_corners[1]);
  std::vector<cv::Point2f> found;
  if (!FindCorners(gray, pattern, &found)) {
    d.Refuse(ReasonCode::kNoTarget, "no chessboard of " + std::to_string(pattern.width) + " x " +
                                        std::to_string(pattern.height) +
                                        " inner corners found in the image");
    return d;
  }
  std::vector<Eigen::Vector2d> corners;
  for (const cv::Point2f& p : found) corners.emplace_back(p.x, p.y);
  return FitChessboardPose(corners, gray.cols, gray.rows, k, target, o);
}

ChessboardCameraDetection FitChessboardPose(const std::vector<Eigen::Vector2d>& corners,
                                            int image_width, int image_height, const Intrinsics& k,
                                            const TargetSpec& target,
                                            const ChessboardPoseOptions& o) {
  ChessboardCameraDetection d;
  d.image_width = image_width;
  d.image_height = image_height;
  d.corners = corners;
  const std::vector<Eigen::Vector3d> board = ChessboardCornersOnBoard(target);
  if (board.size() != corners.size()) {
    d.Refuse(ReasonCode::kPoorFit, "the corners found are not the pattern's");
    return d;
  }

  // First pose: PnP on the corners' rays (x/z, y/z), which a pinhole and a fisheye both give for a
  // board ahead of the camera.
  std::vector<cv::Point2d> normalised;
  for (const Eigen::Vector3d& ray : PixelRays(k, d.corners)) {
    if (ray.z() <= 1e-6) {
      d.Refuse(ReasonCode::kCutByBorder,
               "a chessboard corner lies 90 deg or more off the camera's axis");
      return d;
    }
    normalised.emplace_back(ray.x() / ray.z(), ray.y() / ray.z());
  }
  std::vector<cv::Point3d> object;
  for (const Eigen::Vector3d& p : board) object.emplace_back(p.x(), p.y(), p.z());
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvec, tvec, false,
                    cv::SOLVEPNP_IPPE)) {
    d.Refuse(ReasonCode::kNotConverged,
             "the chessboard's pose could not be solved from its corners");
    return d;
  }
  Rigid3 T(MatrixFromRotationVector(Eigen::Vector3d(rvec[0], rvec[1], rvec[2])),
           Eigen::Vector3d(tvec[0], tvec[1], tvec[2]));

  // Gauss-Newton on the pixel residuals through the lens model: every corner weighs as its pixel
  // noise does (the rays' plane would weigh a fisheye's edge corners more).
  Eigen::MatrixXd J;
  Eigen::VectorXd r = CornerResiduals(k, board, d.corners, T);
  for (int iteration = 0; iteration < kPoseIterations; ++iteration) {
    J = CornerPoseJacobian(k, board, d.corners, T);
    const Eigen::Matrix<double, 6, 1> step = -(J.transpose() * J).ldlt().solve(J.transpose() * r);
    if (!step.allFinite()) break;
    const Rigid3 next = Perturbed(T, step);
    const Eigen::VectorXd r_next = CornerResiduals(k, board, d.corners, next);
    if (r_next.squaredNorm() > r.squaredNorm()) break;
    T = next;
    r = r_next;
    if (step.norm() < kPoseStepTolerance) break;
  }
  J = CornerPoseJacobian(k, board, d.corners, T);
  const double n = static_cast<double>(d.corners.size());
  d.rms_px = std::sqrt(r.squaredNorm() / n);
  if (!std::isfinite(d.rms_px) || d.rms_px > o.max_rms_px) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "the chessboard's corners lie " << d.rms_px
      << " px RMS off a flat board of the given squares (at most " << o.max_rms_px
      << "): a wrong pattern size or square, or intrinsics that are not this camera's";
    d.Refuse(ReasonCode::kPoorFit, s.str());
    return d;
  }
  // Residual variance per coordinate, over 2n residuals less the pose's 6.
  const double sigma2 =
      std::max(r.squaredNorm() / std::max(1.0, 2 * n - 6), o.min_sigma_px * o.min_sigma_px);
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(J.transpose() * J);
  if (!lu.isInvertible()) {
    d.Refuse(ReasonCode::kDegenerate, "the chessboard's corners do not fix its pose");
    return d;
  }
  d.covariance = sigma2 * lu.inverse();
  d.T_camera_board = T;
  d.centre = T.translation();
  d.normal = T.RotationMatrix().col(2);
  if (d.normal.dot(d.centre) > 0) d.normal = -d.normal;
  const std::array<Eigen::Vector3d, 4> outline = BoardOutline(target);
  for (int i = 0; i < 4; ++i) d.outline[i] = T * outline[i];
  d.Accept();
  return d;
}

}  // namespace ringcal
