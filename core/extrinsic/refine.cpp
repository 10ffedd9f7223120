#include "extrinsic/refine.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "extrinsic/matches.h"
#include "extrinsic/point_cost.h"

namespace ringcal::extrinsic {

bool RefineOptions::Check(std::string* why) const {
  if (points_per_circle >= 8 && max_rounds >= 1 && iterations_per_round >= 1 && tukey_c > 0 &&
      min_scale > 0)
    return true;
  if (why)
    *why = "refinement options out of range (8+ points a circle, 1+ rounds, positive scales)";
  return false;
}

namespace {

// The fewest point matches a refinement solves from: the transform's 6 degrees of freedom.
constexpr int kMinResidualBlocks = 6;

class CancelCallback : public ceres::IterationCallback {
 public:
  explicit CancelCallback(const std::atomic<bool>* cancel) : cancel_(cancel) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return cancel_ && cancel_->load() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const std::atomic<bool>* cancel_;
};

}  // namespace

std::vector<double> PoseResiduals(const std::vector<PosePair>& poses, const Rigid3& T, int m) {
  std::vector<double> sum(poses.size(), 0.0);
  std::vector<int> count(poses.size(), 0);
  for (const Match& mt : MatchFeatures(poses, T, m)) {
    sum[mt.pose] += mt.Residual(T).squaredNorm();
    ++count[mt.pose];
  }
  for (size_t i = 0; i < sum.size(); ++i) sum[i] = count[i] ? std::sqrt(sum[i] / count[i]) : 0.0;
  return sum;
}

namespace {

std::vector<double> RobustWeights(const std::vector<Match>& matches, const Rigid3& T,
                                  const std::array<double, kMatchKinds>& scale, double tukey_c) {
  // Each kind's residuals in units of the first kind's noise (circle points, else plane points):
  // Tukey's weight on its own scale, times the ratio of the variances, so that every residual
  // counts as its noise says. With one kind (the ring) the ratio is 1.
  const double reference = ReferenceScale(scale);
  std::vector<double> w(matches.size(), 0.0);
  for (size_t k = 0; k < matches.size(); ++k) {
    const double s = scale[static_cast<int>(matches[k].kind)];
    w[k] =
        TukeyWeight(matches[k].Residual(T).norm(), s, tukey_c) * (reference * reference) / (s * s);
  }
  return w;
}

}  // namespace

RefineSummary RefineExtrinsic(const std::vector<PosePair>& poses, const Rigid3& initial,
                              const RefineOptions& o, const std::atomic<bool>* cancel,
                              const ProgressFn& progress) {
  RefineSummary s;
  s.T_camera_lidar = initial;
  std::string why;
  if (!o.Check(&why)) {
    s.verdict = why;
    s.code = ReasonCode::kBadOptions;
    return s;
  }
  if (poses.size() < 2) {
    s.verdict = "the refinement needs 2 poses at least";
    s.code = ReasonCode::kTooFewPoses;
    return s;
  }
  Rigid3 T = initial;
  std::vector<double> weights;
  double scale = 0;
  CancelCallback callback(cancel);
  for (int round = 0; round < o.max_rounds; ++round) {
    if (cancel && cancel->load()) {
      s.cancelled = true;
      s.verdict = "cancelled";
      return s;
    }
    if (progress)
      progress("refining, round " + std::to_string(round + 1),
               static_cast<double>(round) / o.max_rounds);
    const std::vector<Match> matches = MatchFeatures(poses, T, o.points_per_circle);
    // Noise scale of each kind from its residuals' median (MedianNormPerSigma), then Tukey
    // weights.
    const std::array<double, kMatchKinds> scales = NoiseScales(matches, T, o.min_scale);
    weights = RobustWeights(matches, T, scales, o.tukey_c);
    scale = ReferenceScale(scales);
    double pose[7] = {T.rotation().x(),   T.rotation().y(),    T.rotation().z(),
                      T.rotation().w(),   T.translation().x(), T.translation().y(),
                      T.translation().z()};
    ceres::Problem problem;
    for (size_t k = 0; k < matches.size(); ++k) {
      if (weights[k] <= 0) continue;
      problem.AddResidualBlock(
          MatchedPointCost::Create(matches[k].lidar, matches[k].camera, matches[k].projector,
                                   std::sqrt(weights[k])),
          nullptr, pose);
    }
    if (problem.NumResidualBlocks() < kMinResidualBlocks) {
      s.verdict = "too few consistent points between the camera and lidar features";
      s.code = ReasonCode::kNoCommonFeature;
      return s;
    }
    problem.SetManifold(
        pose,
        new ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = o.iterations_per_round;
    options.callbacks.push_back(&callback);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (summary.termination_type == ceres::USER_FAILURE) {
      s.cancelled = true;
      s.verdict = "cancelled";
      return s;
    }
    if (!summary.IsSolutionUsable()) {
      s.code = ReasonCode::kNotConverged;
      s.verdict = "the refinement failed: " + summary.message;
      return s;
    }
    const Rigid3 next(Eigen::Quaterniond(pose[3], pose[0], pose[1], pose[2]),
                      Eigen::Vector3d(pose[4], pose[5], pose[6]));
    const bool done = TranslationDistance(next, T) < o.converged_translation &&
                      RotationDistance(next, T) < o.converged_rotation;
    T = next;
    s.rounds = round + 1;
    if (done) break;
  }
  s.T_camera_lidar = T;
  s.scale = scale;
  s.pose_rms = PoseResiduals(poses, T, o.points_per_circle);
  // Mean robust weight per pose under the final transform and scales (Tukey's alone, 0..1).
  s.pose_weight.assign(poses.size(), 0.0);
  std::vector<int> count(poses.size(), 0);
  const std::vector<Match> final_matches = MatchFeatures(poses, T, o.points_per_circle);
  const std::array<double, kMatchKinds> scales = NoiseScales(final_matches, T, o.min_scale);
  for (const Match& m : final_matches) {
    s.pose_weight[m.pose] +=
        TukeyWeight(m.Residual(T).norm(), scales[static_cast<int>(m.kind)], o.tukey_c);
    ++count[m.pose];
  }
  for (size_t i = 0; i < poses.size(); ++i) s.pose_weight[i] /= std::max(1, count[i]);
  s.Accept();
  return s;
}

}  // namespace ringcal::extrinsic
