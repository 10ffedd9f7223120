// What the extrinsic solver takes from each pose: the features of the target each sensor
// measured, paired by the id of the feature of the target they are (the ring's hole; a board's
// plane and outline). Each pair gives the solver whatever correspondences both sides hold:
//   circle - circle           points on the lidar's circle to the camera's (paper eq. 20)
//   surface points - plane    the lidar's points on the board to the camera's board plane
//   edge points - outline     the lidar's board edge points to the camera board's edges
// Every feature has a centre and a normal, which the closed-form guess, the consensus over pose
// triples and the outlier test use.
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

struct Segment3 {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
};

// One feature of the target as one sensor measured it, in that sensor's frame. `radius` > 0: a
// circle of that radius about `centre` in the plane of `normal`; otherwise `centre` and `normal`
// are a plane's point and normal (a board's centre).
struct Feature : Circle3 {
  std::string id;                        // which feature of the target: "hole", "board"
  std::vector<Eigen::Vector3d> surface;  // points measured on the feature's plane
  std::vector<Eigen::Vector3d> edges;    // points measured on its border
  std::vector<Segment3> outline;         // its border as straight edges
  // The detector's covariances of `centre` (m^2) and of the unit `normal`; zero when it gave
  // none, which leaves the pose out of the consistency gate (extrinsic/consistency.h).
  Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d normal_covariance = Eigen::Matrix3d::Zero();
  // What an error every pose shares moves `centre` by (m^2): the camera intrinsics estimated from
  // the target. The gate counts it; the transform's covariance takes it from the session, whole.
  Eigen::Matrix3d shared_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d shared_normal_covariance = Eigen::Matrix3d::Zero();  // the same, of `normal`
  bool IsCircle() const { return radius > 0; }
  static Feature Circle(const std::string& id, const Circle3& c) {
    Feature f;
    static_cast<Circle3&>(f) = c;
    f.id = id;
    return f;
  }
};

struct FeaturePair {
  Feature lidar;   // lidar frame
  Feature camera;  // camera frame
};

struct PosePair {
  std::string id;
  std::vector<FeaturePair> features;  // one at least
};

// Each sensor's features of one pose; PairFeatures keeps those both measured, by id.
struct PoseObservations {
  std::string id;
  std::vector<Feature> lidar, camera;
};
PosePair PairFeatures(const PoseObservations& observations);

// The ring's pose: its hole's circle in each frame.
PosePair CirclePair(const std::string& id, const Circle3& lidar, const Circle3& camera);

// m points on the circle, from an orthonormal basis of its plane made by Gram-Schmidt from the
// normal (paper III-C.2).
std::vector<Eigen::Vector3d> SampleCircle(const Circle3& circle, int m);

}  // namespace ringcal::extrinsic
