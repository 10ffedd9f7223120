// The steps of Calibrate() that live in files of their own (calibrate.cpp holds the pose
// selection, the consistency gate and the covariance): one solve of a set of poses, from the
// robust initial guess through the chosen method, and the leave-one-out influence of each pose.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "common/verdict.h"
#include "extrinsic/calibrate.h"

namespace ringcal::extrinsic {

struct Solved : Verdict {
  bool cancelled = false;
  Rigid3 T, initial;
  std::vector<double> rms, weight;
  int rounds = 0;
};

// The transform of `poses`: Arun's guess over the consensus of triples (consensus.h), then the
// method's (refine, arun, icp); each pose's residual and robust weight under it.
Solved Solve(const std::vector<PosePair>& poses, const CalibrateOptions& o,
             const std::atomic<bool>* cancel, const ProgressFn& progress);

// With o.leave_one_out and more than min_poses `used` (all[active[k]] is used[k]): each pose's
// influence, the transform solved without it (out->poses[active[k]].loo_*). False when cancelled
// (out says so).
bool LeaveOneOut(const std::vector<PosePair>& used, const std::vector<size_t>& active,
                 const Solved& solved, const CalibrateOptions& o, const std::atomic<bool>* cancel,
                 const ProgressFn& progress, CalibrateSummary* out);

}  // namespace ringcal::extrinsic
