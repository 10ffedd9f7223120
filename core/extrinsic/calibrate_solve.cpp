// One solve of a set of poses (calibrate_steps.h).
#include "common/status.h"
#include "extrinsic/calibrate_steps.h"
#include "extrinsic/consensus.h"
#include "extrinsic/consistency.h"
#include "extrinsic/icp_reference.h"
#include "extrinsic/matches.h"

namespace ringcal::extrinsic {

Solved Solve(const std::vector<PosePair>& poses, const CalibrateOptions& o,
             const std::atomic<bool>* cancel, const ProgressFn& progress) {
  Solved s;
  auto guess = RobustInitialGuess(poses, o.arun, o.consensus);
  if (!guess) {
    // Too few poses for the closed form, or poses from which it finds no transform.
    s.Refuse(
        guess.code() == StatusCode::kTooFew ? ReasonCode::kTooFewPoses : ReasonCode::kDegenerate,
        guess.message());
    return s;
  }
  s.initial = *guess;
  s.weight.assign(poses.size(), 1.0);
  switch (o.method) {
    case Method::kArun:
      s.T = *guess;
      break;
    case Method::kIcp: {
      auto icp = IcpReference(poses, *guess, o.refine.points_per_circle);
      if (!icp) {
        s.Refuse(icp.code() == StatusCode::kUnsupported ? ReasonCode::kUnsupported
                                                        : ReasonCode::kNotConverged,
                 icp.message());
        return s;
      }
      s.T = *icp;
      break;
    }
    case Method::kRefine: {
      const RefineSummary r = RefineExtrinsic(poses, *guess, o.refine, cancel, progress);
      if (!r.usable) {
        s.cancelled = r.cancelled;
        s.RefuseAs(r);
        return s;
      }
      s.T = r.T_camera_lidar;
      // With every pose's covariances: the solve weighted by them (consistency.h), which they
      // describe; the point matching weighs a far ring's uncertain depth as a near one's.
      if (auto w = WeightedCircleSolve(poses, s.T, {})) s.T = *w;
      s.weight = r.pose_weight;
      s.rounds = r.rounds;
      s.rms = r.pose_rms;
      break;
    }
  }
  if (s.rms.empty()) s.rms = PoseResiduals(poses, s.T, o.refine.points_per_circle);
  s.Accept();
  return s;
}

}  // namespace ringcal::extrinsic
