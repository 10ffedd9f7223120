// The ROS static_transform_publisher and URDF joint exports.
//
// tf's parent -> child transform is the child's pose in the parent frame, T_parent_child, which
// maps child-frame points into the parent frame. With the lidar as child of the camera that is
// T_camera_lidar itself; with ExportOptions::inverse, T_lidar_camera.
#include <cmath>
#include <map>
#include <sstream>

#include "geometry/rotation.h"
#include "io/exports.h"

namespace ringcal::exports {

namespace {

struct Link {
  std::string parent, child;
  Rigid3 T_parent_child;
};

Link MakeLink(const CalibrationResult& r, const ExportOptions& o) {
  if (o.inverse) return {o.lidar_frame, o.camera_frame, r.T_camera_lidar.Inverse()};
  return {o.camera_frame, o.lidar_frame, r.T_camera_lidar};
}

// Turns a parsed T_parent_child into T_camera_lidar; the frame names in the file say which of
// the two directions it holds.
StatusOr<Rigid3> ToCameraLidar(const Rigid3& T_parent_child, const std::string& parent,
                               const std::string& child, const ExportOptions& o) {
  if (parent == o.camera_frame && child == o.lidar_frame) return T_parent_child;
  if (parent == o.lidar_frame && child == o.camera_frame) return T_parent_child.Inverse();
  return Status::Error(StatusCode::kInconsistent, "the frames are '" + parent + "' -> '" + child +
                                                      "', expected '" + o.camera_frame + "' and '" +
                                                      o.lidar_frame + "'");
}

std::string Comment(const Link& l) {
  return "frame '" + l.child + "' as child of '" + l.parent + "': the transform is T_" + l.parent +
         "_" + l.child + ", the pose of '" + l.child + "' in '" + l.parent +
         "' (p_parent = R * p_child + t). The camera frame is the optical frame "
         "(x right, y down, z forward).";
}

}  // namespace

std::string RosText(const CalibrationResult& r, const ExportOptions& o) {
  const Link l = MakeLink(r, o);
  const Eigen::Vector3d& t = l.T_parent_child.translation();
  const Eigen::Quaterniond& q = l.T_parent_child.rotation();
  const std::string x = FormatDouble(t.x()), y = FormatDouble(t.y()), z = FormatDouble(t.z());
  const std::string qx = FormatDouble(q.x()), qy = FormatDouble(q.y()), qz = FormatDouble(q.z()),
                    qw = FormatDouble(q.w());
  const std::string ros2_args = "--x " + x + " --y " + y + " --z " + z + " --qx " + qx + " --qy " +
                                qy + " --qz " + qz + " --qw " + qw + " --frame-id " + l.parent +
                                " --child-frame-id " + l.child;
  const std::string ros1_args = x + " " + y + " " + z + " " + qx + " " + qy + " " + qz + " " + qw +
                                " " + l.parent + " " + l.child;
  const std::string name = l.parent + "_to_" + l.child;
  std::ostringstream s;
  s << "# ringcal calibration: " << Comment(l) << "\n"
    << "# ROS 2:\n"
    << "ros2 run tf2_ros static_transform_publisher " << ros2_args << "\n"
    << "# ROS 1:\n"
    << "rosrun tf2_ros static_transform_publisher " << ros1_args << "\n"
    << "# ROS 2 launch (XML):\n"
    << "#   <node pkg=\"tf2_ros\" exec=\"static_transform_publisher\" name=\"" << name
    << "\" args=\"" << ros2_args << "\"/>\n"
    << "# ROS 1 launch:\n"
    << "#   <node pkg=\"tf2_ros\" type=\"static_transform_publisher\" name=\"" << name
    << "\" args=\"" << ros1_args << "\"/>\n";
  return s.str();
}

std::string UrdfText(const CalibrationResult& r, const ExportOptions& o) {
  const Link l = MakeLink(r, o);
  const Eigen::Vector3d& t = l.T_parent_child.translation();
  const Eigen::Vector3d rpy = RollPitchYawFromMatrix(l.T_parent_child.RotationMatrix());
  std::ostringstream s;
  s << "<!-- ringcal calibration: " << Comment(l)
    << " rpy = fixed-axis roll about x, pitch about y, yaw about z. -->\n"
    << "<joint name=\"" << l.parent << "_to_" << l.child << "\" type=\"fixed\">\n"
    << "  <parent link=\"" << l.parent << "\"/>\n"
    << "  <child link=\"" << l.child << "\"/>\n"
    << "  <origin xyz=\"" << FormatDouble(t.x()) << " " << FormatDouble(t.y()) << " "
    << FormatDouble(t.z()) << "\" rpy=\"" << FormatDouble(rpy.x()) << " " << FormatDouble(rpy.y())
    << " " << FormatDouble(rpy.z()) << "\"/>\n"
    << "</joint>\n";
  return s.str();
}

StatusOr<Rigid3> ParseRos(const std::string& text, const ExportOptions& o) {
  // The ROS 2 command line is the reference; the others repeat it.
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ros2 run tf2_ros static_transform_publisher", 0) != 0) continue;
    std::istringstream ls(line);
    std::string word;
    std::map<std::string, std::string> flags;
    while (ls >> word)
      if (word.rfind("--", 0) == 0 && ls >> flags[word.substr(2)]) {
      }
    double v[7];
    const char* keys[7] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    for (int i = 0; i < 7; ++i) {
      if (!flags.count(keys[i]))
        return Status::Error(StatusCode::kNotFound, std::string("no --") + keys[i] + " flag");
      char* end = nullptr;
      v[i] = std::strtod(flags[keys[i]].c_str(), &end);
      if (*end != '\0')
        return Status::Error(StatusCode::kBadValue,
                             std::string("--") + keys[i] + " is not a number");
    }
    if (!flags.count("frame-id") || !flags.count("child-frame-id"))
      return Status::Error(StatusCode::kNotFound, "no --frame-id or --child-frame-id");
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (std::abs(q.norm() - 1.0) > kReadTolerance)
      return Status::Error(StatusCode::kBadValue, "the quaternion is not unit");
    return ToCameraLidar(Rigid3(q, Eigen::Vector3d(v[0], v[1], v[2])), flags["frame-id"],
                         flags["child-frame-id"], o);
  }
  return Status::Error(StatusCode::kNotFound,
                       "no 'ros2 run tf2_ros static_transform_publisher' line");
}

namespace {
// The value of the first `prefix"VALUE"` in text after `from` (std::string::npos: none); scanned
// by hand, since std::regex recurses once per character and a long value overflows the stack.
std::string QuotedAfter(const std::string& text, const std::string& prefix, size_t from = 0,
                        size_t* end = nullptr) {
  const size_t start = text.find(prefix, from);
  if (start == std::string::npos) return "";
  const size_t open = start + prefix.size();
  const size_t close = text.find('"', open);
  if (close == std::string::npos) return "";
  if (end) *end = close + 1;
  return text.substr(open, close - open);
}
}  // namespace

StatusOr<Rigid3> ParseUrdf(const std::string& text, const ExportOptions& o) {
  const std::string p = QuotedAfter(text, "<parent link=\""),
                    c = QuotedAfter(text, "<child link=\"");
  if (p.empty() || c.empty())
    return Status::Error(StatusCode::kNotFound, "no <parent link> or <child link>");
  size_t after_xyz = 0;
  const std::string xyz_text = QuotedAfter(text, "<origin xyz=\"", 0, &after_xyz);
  const std::string rpy_text = xyz_text.empty() || text.compare(after_xyz, 6, " rpy=\"") != 0
                                   ? std::string()
                                   : QuotedAfter(text, " rpy=\"", after_xyz);
  if (xyz_text.empty() || rpy_text.empty())
    return Status::Error(StatusCode::kNotFound, "no <origin xyz=... rpy=...>");
  std::istringstream xyz(xyz_text), rpy(rpy_text);
  Eigen::Vector3d t, a;
  if (!(xyz >> t.x() >> t.y() >> t.z()) || !(rpy >> a.x() >> a.y() >> a.z()))
    return Status::Error(StatusCode::kBadValue,
                         "<origin> xyz and rpy should hold three numbers each");
  return ToCameraLidar(Rigid3(MatrixFromRollPitchYaw(a.x(), a.y(), a.z()), t), p, c, o);
}

}  // namespace ringcal::exports
