#include "camera/chessboard.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "common/files.h"
#include "domain/target.h"
#include "io/image_io.h"

namespace ringcal {

int SubPixelHalfWindow(const std::vector<cv::Point2f>& corners, int columns) {
  constexpr int kLargestHalfPx = 11, kSmallestHalfPx = 2;
  constexpr double kOfNeighbour = 0.4;
  double nearest = INFINITY;
  for (size_t i = 0; i < corners.size(); ++i) {
    if ((i + 1) % static_cast<size_t>(columns) != 0 && i + 1 < corners.size())
      nearest = std::min(nearest, static_cast<double>(cv::norm(corners[i + 1] - corners[i])));
    if (i + static_cast<size_t>(columns) < corners.size())
      nearest = std::min(nearest, static_cast<double>(cv::norm(corners[i + columns] - corners[i])));
  }
  if (!std::isfinite(nearest)) return kLargestHalfPx;
  return std::clamp(static_cast<int>(kOfNeighbour * nearest), kSmallestHalfPx, kLargestHalfPx);
}

bool ChessboardOptions::Check(std::string* why) const {
  if (lens == LensModel::kFisheye && fix_aspect_ratio) {
    if (why) *why = "cv::fisheye's calibration cannot hold fx = fy (no --fix-aspect-ratio)";
    return false;
  }
  if (columns >= 2 && rows >= 2 && columns <= kMaxInnerCorners && rows <= kMaxInnerCorners &&
      square > 0 &&
      (distortion_coefficients == 4 || distortion_coefficients == 5 ||
       distortion_coefficients == 8))
    return true;
  if (why)
    *why = "the chessboard needs 2 to " + std::to_string(kMaxInnerCorners) +
           " inner corners a side, a positive square size, and 4, 5 or 8 distortion coefficients";
  return false;
}

StatusOr<ChessboardCalibration> CalibrateFromChessboards(
    const std::vector<std::filesystem::path>& images, const ChessboardOptions& o) {
  std::string why;
  if (!o.Check(&why)) return Status::Error(StatusCode::kBadValue, why);
  const cv::Size pattern(o.columns, o.rows);
  std::vector<cv::Point3f> board;
  for (int r = 0; r < o.rows; ++r)
    for (int c = 0; c < o.columns; ++c)
      board.emplace_back(static_cast<float>(c * o.square), static_cast<float>(r * o.square), 0.0f);
  ChessboardCalibration out;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::Size size;
  for (const auto& path : images) {
    auto image = ReadImage(path);
    if (!image) return image.status();
    if (size.area() == 0) size = image->size();
    if (image->size() != size)
      return Status::Error(StatusCode::kInconsistent,
                           FileError(path, "its size differs from the first image's"));
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(*image, pattern, found,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      out.skipped.push_back(path.string() + ": no " + std::to_string(o.columns) + "x" +
                            std::to_string(o.rows) + " chessboard found");
      continue;
    }
    const int half = SubPixelHalfWindow(found, o.columns);
    // cornerSubPix stops when a corner moves less than kSubPixelEpsilonPx in a step, or after
    // kSubPixelIterations steps.
    constexpr int kSubPixelIterations = 30;
    constexpr double kSubPixelEpsilonPx = 0.01;
    cv::cornerSubPix(*image, found, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT,
                                      kSubPixelIterations, kSubPixelEpsilonPx));
    corners.push_back(found);
    object.push_back(board);
    out.used.push_back(path.string());
  }
  // Three views of a plane fix a camera's focal lengths, principal point and distortion; fewer
  // leave them to each other.
  constexpr size_t kMinViews = 3, kRecommendedViews = 10;
  if (corners.size() < kMinViews)
    return Status::Error(StatusCode::kTooFew,
                         "the chessboard was found in " + std::to_string(corners.size()) +
                             " images; " + std::to_string(kMinViews) + " are needed at least (" +
                             std::to_string(kRecommendedViews) + " or more recommended)");
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
  std::vector<cv::Mat> rvecs, tvecs;
  const bool fisheye = o.lens == LensModel::kFisheye;
  try {
    if (fisheye) {
      const int flags = cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW;
      out.rms_px =
          cv::fisheye::calibrate(object, corners, size, K, D, rvecs, tvecs, flags,
                                 cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                                  kCalibrationIterations, kCalibrationEpsilon));
    } else {
      int flags = o.fix_aspect_ratio ? cv::CALIB_FIX_ASPECT_RATIO : 0;
      if (o.distortion_coefficients == 4) flags |= cv::CALIB_FIX_K3;
      if (o.distortion_coefficients == 8) flags |= cv::CALIB_RATIONAL_MODEL;
      out.rms_px = cv::calibrateCamera(object, corners, size, K, D, rvecs, tvecs, flags);
    }
  } catch (const cv::Exception& e) {
    return Status::Error(StatusCode::kNotDetermined, "OpenCV's calibration failed: " + e.msg);
  }
  Intrinsics& k = out.intrinsics;
  k.lens = o.lens;
  k.fx = K.at<double>(0, 0);
  k.fy = K.at<double>(1, 1);
  k.cx = K.at<double>(0, 2);
  k.cy = K.at<double>(1, 2);
  D.convertTo(D, CV_64F);
  k.distortion.assign(D.begin<double>(), D.end<double>());
  k.distortion.resize(fisheye ? 4 : static_cast<size_t>(o.distortion_coefficients), 0.0);
  k.image_width = size.width;
  k.image_height = size.height;
  if (!k.Check(&why))
    return Status::Error(StatusCode::kNotDetermined,
                         "the chessboard calibration gave unusable intrinsics: " + why);
  return out;
}

}  // namespace ringcal
