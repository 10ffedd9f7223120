#include "extrinsic/icp_reference.h"

#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include "common/quiet_libraries.h"

namespace ringcal::extrinsic {

namespace {

// PCL's ICP run to convergence: its iterations at most, and its stops on the transform's change
// and on the fitness's, far below the circles' noise. kIcpMaxCorrespondenceM (m) is the farthest
// correspondence it keeps, more than the ring's outer diameter (0.66 m). Its transform, estimated
// from single-precision points (pcl::PointXYZ), is taken when orthonormal to kIcpOrthonormality.
constexpr int kIcpIterations = 200;
constexpr double kIcpEpsilon = 1e-12;
constexpr double kIcpMaxCorrespondenceM = 1.0;
constexpr double kIcpOrthonormality = 1e-4;

}  // namespace

StatusOr<Rigid3> IcpReference(const std::vector<PosePair>& poses, const Rigid3& initial,
                              int points_per_circle) {
  QuietThirdPartyLogging();  // "not enough correspondences": the status below says it
  pcl::PointCloud<pcl::PointXYZ>::Ptr source(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr target(new pcl::PointCloud<pcl::PointXYZ>);
  for (const PosePair& pose : poses)
    for (const FeaturePair& p : pose.features) {
      if (!p.lidar.IsCircle() || !p.camera.IsCircle())
        return Status::Error(StatusCode::kUnsupported,
                             "the ICP reference matches circles only; this target has none");
      for (const Eigen::Vector3d& q : SampleCircle(p.lidar, points_per_circle))
        source->push_back(
            pcl::PointXYZ(q.cast<float>().x(), q.cast<float>().y(), q.cast<float>().z()));
      for (const Eigen::Vector3d& q : SampleCircle(p.camera, points_per_circle))
        target->push_back(
            pcl::PointXYZ(q.cast<float>().x(), q.cast<float>().y(), q.cast<float>().z()));
    }
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> icp;
  icp.setInputSource(source);
  icp.setInputTarget(target);
  icp.setMaximumIterations(kIcpIterations);
  icp.setTransformationEpsilon(kIcpEpsilon);
  icp.setEuclideanFitnessEpsilon(kIcpEpsilon);
  icp.setMaxCorrespondenceDistance(kIcpMaxCorrespondenceM);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned, initial.Matrix());
  if (!icp.hasConverged())
    return Status::Error(StatusCode::kNotDetermined, "PCL's ICP did not converge");
  const Eigen::Matrix4d m = icp.getFinalTransformation();
  return Rigid3::FromMatrix(m, kIcpOrthonormality);
}

}  // namespace ringcal::extrinsic
