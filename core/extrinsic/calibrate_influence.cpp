// The leave-one-out influence of each pose (calibrate_steps.h).
#include <algorithm>

#include "extrinsic/calibrate_steps.h"

namespace ringcal::extrinsic {

namespace {

// Refinement rounds of each leave-one-out solve, which starts from the whole solve's transform a
// pose away from its own and converges in two or three.
constexpr int kLeaveOneOutRounds = 5;

}  // namespace

bool LeaveOneOut(const std::vector<PosePair>& used, const std::vector<size_t>& active,
                 const Solved& solved, const CalibrateOptions& o, const std::atomic<bool>* cancel,
                 const ProgressFn& progress, CalibrateSummary* out) {
  if (!o.leave_one_out || used.size() <= static_cast<size_t>(o.min_poses)) return true;
  CalibrateOptions loo = o;
  loo.refine.max_rounds = std::min(o.refine.max_rounds, kLeaveOneOutRounds);
  for (size_t k = 0; k < used.size(); ++k) {
    if (cancel && cancel->load()) {
      out->outcome = CalibrateSummary::Outcome::kCancelled;
      out->message = "cancelled";
      return false;
    }
    if (progress)
      progress("leave-one-out " + std::to_string(k + 1) + "/" + std::to_string(used.size()),
               static_cast<double>(k) / used.size());
    std::vector<PosePair> rest;
    for (size_t j = 0; j < used.size(); ++j)
      if (j != k) rest.push_back(used[j]);
    const Solved s = Solve(rest, loo, cancel, {});
    if (s.cancelled) {  // the last pose's too: a cancelled run presents no transform
      out->outcome = CalibrateSummary::Outcome::kCancelled;
      out->message = "cancelled";
      return false;
    }
    if (!s.usable) continue;
    PoseVerdict& v = out->poses[active[k]];
    v.loo_translation = TranslationDistance(s.T, solved.T);
    v.loo_rotation = RotationDistance(s.T, solved.T);
    v.loo_computed = true;
    const FeaturePair& f = used[k].features.front();
    v.loo_prediction = Prediction{s.T * f.lidar.centre, f.camera.centre};
  }
  return true;
}

}  // namespace ringcal::extrinsic
