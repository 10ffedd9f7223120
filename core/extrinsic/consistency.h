// The consistency gate: are the residuals of the poses in a solve explained by the detections'
// own uncertainty? Each pose's circle residuals under the solved transform (the camera centre
// against the lidar centre carried into the camera frame, and the same for the normals) are
// weighed by the covariance both detectors reported for them, plus what the camera intrinsics'
// uncertainty moves a camera circle by. The sum over the poses is chi-square with 5 degrees of
// freedom a circle (3 for the centre, 2 for the normal) less the transform's 6, when the
// covariances are right; a set above its quantile at kConsistencyLevel does not hang together
// (a mismatched image/scan pair, a detection of something else), whatever the relative outlier
// test of calibrate.cpp said, which only compares the poses with each other.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "extrinsic/pose_pair.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

// One set of consistent poses in a thousand is refused by the gate (the chi-square test's level).
// The gate is for gross disagreement, metres where millimetres are expected; a stricter level
// would refuse sets whose only fault is covariances a little too small.
constexpr double kConsistencyLevel = 0.001;

struct PoseChiSquare {
  double chi2 = 0;  // the pose's normalised squared residual
  int dof = 0;      // 5 a circle; 0 when its features carry no covariance (not tested)
};

// Each pose's chi-square under T. `relative_depth_sigma`: a relative error of the camera's depths
// that the camera covariances do not hold (CalibrateOptions::camera_scale_sigma), added along each
// camera centre's ray.
std::vector<PoseChiSquare> PoseChiSquares(const std::vector<PosePair>& poses, const Rigid3& T,
                                          double relative_depth_sigma);

// The quantile of chi-square with `dof` degrees of freedom that a consistent set exceeds with
// probability kConsistencyLevel.
double ConsistencyLimit(int dof);

struct ConsistencyTest {
  bool tested = false;  // every pose carried covariances and the degrees of freedom are positive
  bool consistent = true;
  double chi2 = 0, limit = 0;
  int dof = 0;
};

// The pose that stands out among poses solved together, if one does: its chi-square, over the
// poses' typical one (their median chi-square over its expectation, when above 1: a common
// under-statement of the covariances does not make every pose an outlier), above the quantile at
// kConsistencyLevel / n (one pose of n tested).
std::optional<size_t> PoseOutlier(const std::vector<PoseChiSquare>& poses);

// The gate over the poses solved together, from their chi-squares under their solution: the sum
// against chi-square with their degrees of freedom less the transform's 6.
ConsistencyTest TestConsistency(const std::vector<PoseChiSquare>& poses);
// The same from the poses and T.
ConsistencyTest TestConsistency(const std::vector<PosePair>& poses, const Rigid3& T,
                                double relative_depth_sigma);

// The generalised least squares over the circles' centres and normals, each pose weighed by its
// covariances (those with a non-positive weight left out), from `start`: the solve whose
// covariance DetectionCovariance gives. None when a pose carries no covariance.
std::optional<Rigid3> WeightedCircleSolve(const std::vector<PosePair>& poses, const Rigid3& start,
                                          const std::vector<double>& weights);

// The transform's covariance over [rotation vector of a right perturbation (rad), translation
// (m)] from the detections' own covariances: (sum J' S^-1 J)^-1 over the circles of the poses
// with a positive weight (empty: all), the centres' and the normals' covariances each scaled by
// their variance component: their residuals' chi-square (the shared part of the covariance
// counted, its effect on T left to the caller) over their redundancy, the detectors' own
// covariances counted as a prior. `birge`: the square root of the whole chi-square over its
// degrees of freedom. False when a pose carries no covariance or the poses fix no transform.
bool DetectionCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                         const std::vector<double>& weights, Eigen::Matrix<double, 6, 6>* cov,
                         double* birge);

}  // namespace ringcal::extrinsic
