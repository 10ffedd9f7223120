#include "io/opencv_matrix.h"

namespace ringcal {

Status CheckOpenCvMatrix(const cv::FileNode& node, const std::string& key, int max_values) {
  if (!node.isMap())
    return Status::Error(
        StatusCode::kBadValue,
        "'" + key + "' should be an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data)");
  const cv::FileNode rows = node["rows"], cols = node["cols"], data = node["data"];
  if (!rows.isInt() || !cols.isInt())
    return Status::Error(StatusCode::kBadValue,
                         "'" + key + "': 'rows' and 'cols' should be whole numbers");
  const int r = static_cast<int>(rows), c = static_cast<int>(cols);
  if (r < 1 || c < 1 || r > max_values || c > max_values || r * c > max_values)
    return Status::Error(r < 1 || c < 1 ? StatusCode::kBadValue : StatusCode::kTooLarge,
                         "'" + key + "' claims " + std::to_string(r) + "x" + std::to_string(c) +
                             " values, more than the " + std::to_string(max_values) +
                             " it should hold");
  if (!data.isSeq() || static_cast<int>(data.size()) != r * c)
    return Status::Error(
        !data.isSeq() ? StatusCode::kBadValue : StatusCode::kInconsistent,
        "'" + key + "': 'data' should hold rows x cols = " + std::to_string(r * c) + " values");
  return Status::Ok();
}

}  // namespace ringcal
