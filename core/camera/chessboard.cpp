#include "camera/chessboard.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "common/files.h"
#include "io/image_io.h"

namespace ringcal {

bool ChessboardOptions::Check(std::string* why) const {
  if (columns >= 2 && rows >= 2 && square > 0 &&
      (distortion_coefficients == 4 || distortion_coefficients == 5 ||
       distortion_coefficients == 8))
    return true;
  if (why)
    *why =
        "the chessboard needs 2x2 inner corners or more, a positive square size, and 4, 5 or 8 "
        "distortion coefficients";
  return false;
}

StatusOr<ChessboardCalibration> CalibrateFromChessboards(
    const std::vector<std::filesystem::path>& images, const ChessboardOptions& o) {
  std::string why;
  if (!o.Check(&why)) return Status::Error(why);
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
      return Status::Error(FileError(path, "its size differs from the first image's"));
    std::vector<cv::Point2f> found;
    if (!cv::findChessboardCorners(*image, pattern, found,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      out.skipped.push_back(path.string() + ": no " + std::to_string(o.columns) + "x" +
                            std::to_string(o.rows) + " chessboard found");
      continue;
    }
    cv::cornerSubPix(*image, found, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 0.01));
    corners.push_back(found);
    object.push_back(board);
    out.used.push_back(path.string());
  }
  if (corners.size() < 3)
    return Status::Error("the chessboard was found in " + std::to_string(corners.size()) +
                         " images; 3 are needed at least (10 or more recommended)");
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D;
  int flags = o.fix_aspect_ratio ? cv::CALIB_FIX_ASPECT_RATIO : 0;
  if (o.distortion_coefficients == 4) flags |= cv::CALIB_FIX_K3;
  if (o.distortion_coefficients == 8) flags |= cv::CALIB_RATIONAL_MODEL;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    out.rms_px = cv::calibrateCamera(object, corners, size, K, D, rvecs, tvecs, flags);
  } catch (const cv::Exception& e) {
    return Status::Error("OpenCV's calibration failed: " + e.msg);
  }
  Intrinsics& k = out.intrinsics;
  k.fx = K.at<double>(0, 0);
  k.fy = K.at<double>(1, 1);
  k.cx = K.at<double>(0, 2);
  k.cy = K.at<double>(1, 2);
  k.distortion.assign(D.begin<double>(), D.end<double>());
  k.distortion.resize(static_cast<size_t>(o.distortion_coefficients), 0.0);
  k.image_width = size.width;
  k.image_height = size.height;
  if (!k.Check(&why))
    return Status::Error("the chessboard calibration gave unusable intrinsics: " + why);
  return out;
}

}  // namespace ringcal
