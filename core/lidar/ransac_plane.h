// The largest plane among points: RANSAC from PCL's sample consensus, the model refined by least
// squares on its inliers and the inliers taken again with it (what pcl::SACSegmentation does).
// Called here rather than through SACSegmentation: loading PCL's segmentation library, which
// nothing else of ringcal needs, cost every command 0.08 s at start-up.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace ringcal::lidar {

struct RansacPlane {
  Eigen::Vector3d normal;  // unit; normal . p + offset = 0 on the plane
  double offset = 0;
  std::vector<size_t> inliers;  // indices into the points, within the threshold of the plane
};

// nullopt when there is no plane (fewer than 3 points, or all on a line).
std::optional<RansacPlane> FindLargestPlane(const std::vector<Eigen::Vector3d>& points,
                                            double threshold, int max_iterations);

}  // namespace ringcal::lidar
