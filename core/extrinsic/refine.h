// The refinement of paper Algorithm 1 (III-C.2): points sampled on every pose's lidar circle,
// matched under the current transform to their nearest points on the pose's camera circle, eq.
// 19-20 minimised by Levenberg-Marquardt (Ceres, on the SE(3) manifold: unit quaternion x R^3),
// with robust weights from Tukey's biweight M-estimator whose noise scale is re-estimated from the
// residuals (MAD) every round, until the transform stops moving.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "common/progress.h"
#include "common/verdict.h"
#include "extrinsic/pose_pair.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

struct RefineOptions {
  int points_per_circle = 36;           // m of the paper
  int max_rounds = 30;                  // match / minimise / re-weight rounds
  int iterations_per_round = 25;        // Levenberg-Marquardt iterations in a round
  double tukey_c = 4.685;               // biweight constant, in units of the noise scale
  double min_scale = 0.0005;            // m, the noise scale never drops below this
  double converged_translation = 1e-6;  // m, change of t between rounds
  double converged_rotation = 1e-7;     // rad, change of R between rounds
  bool Check(std::string* why) const;
};

struct RefineSummary : Verdict {
  bool cancelled = false;
  Rigid3 T_camera_lidar;
  int rounds = 0;
  double scale = 0;                 // m, final robust noise scale of the point residuals
  std::vector<double> pose_rms;     // m, RMS of each pose's point residuals
  std::vector<double> pose_weight;  // mean robust weight of each pose's points, 0..1
};

RefineSummary RefineExtrinsic(const std::vector<PosePair>& poses, const Rigid3& initial,
                              const RefineOptions& options = {},
                              const std::atomic<bool>* cancel = nullptr,
                              const ProgressFn& progress = {});

// Point residuals of each pose under T (nearest-neighbour matched), as RefineSummary::pose_rms.
std::vector<double> PoseResiduals(const std::vector<PosePair>& poses, const Rigid3& T, int m);

// The 6x6 covariance of T over [rotation vector of a right perturbation (rad), translation (m)],
// from the circles' centre and normal residuals under T (first-order, noise scaled from those
// residuals), each pose weighted by `weights` (empty = all 1). To it is added what a common
// relative error of the camera's depths (camera_scale_sigma: the focal length's uncertainty and
// the edge localisation's bias, the same sign in every pose) does to t; averaging over poses does
// not remove it, so the residuals cannot show it.
// Poses with boards (planes and edges, no circle) take the sandwich covariance over the
// refinement's matches under T, clustered by pose (extrinsic/covariance.cpp).
bool ExtrinsicCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                         const std::vector<double>& weights, double camera_scale_sigma,
                         Eigen::Matrix<double, 6, 6>* covariance, const RefineOptions& refine = {});

}  // namespace ringcal::extrinsic
