#include "lidar/ransac_plane.h"

#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

namespace ringcal::lidar {

std::optional<RansacPlane> FindLargestPlane(const std::vector<Eigen::Vector3d>& points,
                                            double threshold, int max_iterations) {
  if (points.size() < 3) return std::nullopt;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(
      new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud));
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, threshold);
  ransac.setMaxIterations(max_iterations);
  if (!ransac.computeModel()) return std::nullopt;
  pcl::Indices inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients, refined;
  ransac.getModelCoefficients(coefficients);
  if (inliers.size() < 3 || coefficients.size() != 4) return std::nullopt;
  model->optimizeModelCoefficients(inliers, coefficients, refined);
  model->selectWithinDistance(refined, threshold, inliers);
  const Eigen::Vector3d n(refined[0], refined[1], refined[2]);
  const double norm = n.norm();
  if (!(norm > 0)) return std::nullopt;
  RansacPlane plane;
  plane.normal = n / norm;
  plane.offset = refined[3] / norm;
  plane.inliers.assign(inliers.begin(), inliers.end());
  return plane;
}

}  // namespace ringcal::lidar
