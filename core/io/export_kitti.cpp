// The KITTI calib_velo_to_cam.txt export. KITTI's parsers read "key: values" lines, so the file
// holds no comment; its keys R and T are the lidar (velodyne) -> camera rotation and translation.
#include <sstream>

#include "io/exports.h"

namespace ringcal::exports {

std::string KittiText(const CalibrationResult& r) {
  std::ostringstream s;
  s << "calib_time: " << (r.created.empty() ? NowIso8601() : r.created) << "\n";
  const Eigen::Matrix3d R = r.T_camera_lidar.RotationMatrix();
  s << "R:";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s << " " << FormatDouble(R(i, j));
  s << "\nT:";
  for (int i = 0; i < 3; ++i) s << " " << FormatDouble(r.T_camera_lidar.translation()(i));
  s << "\ndelta_f: 0 0\ndelta_c: 0 0\n";
  return s.str();
}

StatusOr<Rigid3> ParseKitti(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<double> R, T;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    std::vector<double>* out = key == "R:" ? &R : key == "T:" ? &T : nullptr;
    if (!out) continue;
    double v;
    while (ls >> v) out->push_back(v);
    if (!ls.eof())
      return Status::Error(StatusCode::kBadValue,
                           "line '" + key + "' holds something that is not a number");
  }
  if (R.size() != 9) return Status::Error(StatusCode::kNotFound, "no line 'R:' with 9 numbers");
  if (T.size() != 3) return Status::Error(StatusCode::kNotFound, "no line 'T:' with 3 numbers");
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = R[3 * i + j];
    m(i, 3) = T[i];
  }
  return Rigid3::FromMatrix(m);
}

}  // namespace ringcal::exports
