// What the extrinsic solver takes from each pose: the hole's circle seen by each sensor.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ringcal::extrinsic {

struct Circle3 {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit
  double radius = 0;
};

struct PosePair {
  std::string id;
  Circle3 lidar;   // lidar frame
  Circle3 camera;  // camera frame
};

// m points on the circle, from an orthonormal basis of its plane made by Gram-Schmidt from the
// normal (paper III-C.2).
std::vector<Eigen::Vector3d> SampleCircle(const Circle3& circle, int m);

}  // namespace ringcal::extrinsic
