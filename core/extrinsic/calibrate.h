// The whole extrinsic solve from the poses' circle pairs: checks for degenerate input, Arun's
// guess, the robust refinement (or the Arun-only and ICP references), the flagging of poses whose
// circles disagree, the covariance and the leave-one-pose-out influence.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "domain/result.h"
#include "extrinsic/accuracy.h"
#include "extrinsic/arun.h"
#include "extrinsic/consensus.h"
#include "extrinsic/consistency.h"
#include "extrinsic/next_pose.h"
#include "extrinsic/pose_pair.h"
#include "extrinsic/refine.h"

namespace ringcal::extrinsic {

enum class Method { kRefine, kArun, kIcp };  // "refine", "arun", "icp"
std::string ToString(Method method);
std::optional<Method> MethodFromString(const std::string& name);

// m: the largest max_translation_sigma may be set to; a 10 m limit on a rig's 1-sigma limits
// nothing (0 is the way to say no limit).
constexpr double kMaxTranslationSigmaLimit = 10;

struct CalibrateOptions {
  Method method = Method::kRefine;
  ArunOptions arun;
  ConsensusOptions consensus;  // the RANSAC over triples the solve starts from
  RefineOptions refine;
  // A pose is set aside when its residual exceeds all of: outlier_factor x the median pose
  // residual, the median plus outlier_mads robust deviations, and outlier_floor.
  double outlier_factor = 3.0;
  double outlier_mads = 5.0;
  double outlier_floor = 0.02;     // m
  int min_poses = 3;               // the fewest a transform is solved from (three circles)
  int recommended_poses = 6;       // the paper asks for 6
  double min_spread_ratio = 0.02;  // second over first singular value of the lidar centres
  bool leave_one_out = true;
  // Relative 1-sigma of a depth error common to all camera poses (see ExtrinsicCovariance). The
  // default is what ringcal's ring detection shows on simulated images with exact intrinsics
  // (median depth error 0.009 %, bench/camera_accuracy.cpp); with it the spread of the results
  // over 20 simulated rigs is 0.8-1.4 times the reported 1-sigma on every axis
  // (bench/extrinsic_accuracy.cpp). With intrinsics of a real camera, whose focal length is
  // rarely known better than 0.1 %, raise it to that.
  double camera_scale_sigma = 0.0001;
  // The precision gate (pipeline::Session::Solve): a result whose translation 1-sigma (the norm
  // over x, y, z) is above this is refused, not presented (m; 0: no limit). 10 mm keeps a result's
  // 3-sigma within 3 cm, what a lidar point misplaced by it costs at 20 m: 0.1 deg of bearing.
  double max_translation_sigma = 0.010;  // at most kMaxTranslationSigmaLimit
  // Whether Calibrate refuses poses that fail the consistency gate as a whole (kInconsistent).
  // The session turns it off and decides after refining the intrinsics with the lidar, which can
  // remove the error every pose shares.
  bool refuse_inconsistent = true;
  // Whether every value is in its range; else *why names the first that is not, and its value.
  bool Check(std::string* why) const;
};

// A pose's outcome in the result file (id, used, residual, reason) and what the solve also knows
// of it.
struct PoseVerdict : PoseOutcome {
  double weight = 1;                             // mean robust weight
  double loo_translation = 0, loo_rotation = 0;  // m and rad the result moves without this pose
  bool loo_computed = false;  // false: leave-one-out off, or too few poses to leave one out
  // With loo_computed: the pose's (first feature's) centre as the transform solved without the
  // pose predicts it in the camera frame, beside the camera's own.
  std::optional<Prediction> loo_prediction;
  // The consistency gate's chi-square of the pose under the result, over `chi2_dof` degrees of
  // freedom (0: the pose's detections carry no covariance, not tested).
  double chi2 = 0;
  int chi2_dof = 0;
  bool inconsistent = false;  // set aside by the consistency gate
};

struct CalibrateSummary {
  // kInconsistent: the poses disagree beyond their detections' uncertainty and no consistent set
  // of min_poses is left (extrinsic/consistency.h); kTooUncertain: the result's 1-sigma is above
  // max_translation_sigma. Both are refusals: no transform is presented.
  enum class Outcome { kOk, kNotPossible, kInconsistent, kTooUncertain, kCancelled };
  bool Refused() const {
    return outcome == Outcome::kInconsistent || outcome == Outcome::kTooUncertain;
  }
  Outcome outcome = Outcome::kNotPossible;
  std::string message;  // unless kOk: what the user can do
  // The message's reason as a code (kOk when solved; a cancelled solve keeps kUnspecified).
  ReasonCode code = ReasonCode::kUnspecified;
  Rigid3 T_camera_lidar;
  Rigid3 initial_guess;  // Arun's
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
  std::vector<PoseVerdict> poses;  // in the input order
  ConsistencyTest consistency;     // of the poses used, under the result
  std::string inconsistency;       // when that failed: why, what to check (the refusal's message)
  // What to doubt in a result presented, in words and, one for one, as codes: set through Warn.
  std::vector<std::string> warnings;
  std::vector<ReasonCode> warning_codes;
  void Warn(ReasonCode code, std::string text, bool first = false) {
    warnings.insert(first ? warnings.begin() : warnings.end(), std::move(text));
    warning_codes.insert(first ? warning_codes.begin() : warning_codes.end(), code);
  }
  bool Warned(ReasonCode code) const {
    return std::find(warning_codes.begin(), warning_codes.end(), code) != warning_codes.end();
  }
  double residual_rms = 0;  // m, over the used poses
  int rounds = 0;
  // With board edges: how far out of the camera's board outline the lidar's edge points lie,
  // rad of their range (EdgeOffset, matches.h: the lidar beam's spot).
  std::optional<double> edge_offset;
  // With the ring, when its poses show one: how much smaller the lidar sees the hole, rad of the
  // range (the spot's half-angle as the hole shows it; lidar/lidar_spot.h, set by the session).
  std::optional<double> hole_shrink;
  // How accurate the result is without ground truth (extrinsic/accuracy.h), and which pose to add
  // next (extrinsic/next_pose.h); both set by the session, which knows the camera.
  std::optional<Accuracy> accuracy;
  std::optional<NextPoseHint> next_pose;
};

// Whether poses that fail the consistency gate as a whole, none standing out, are to be refused:
// when the 1-sigma (scaled by their excess scatter) is missing or above max_translation_sigma.
// A small excess, which detections' covariances a little too small give, only widens the 1-sigma.
bool InconsistencyMatters(const CalibrateSummary& summary, const CalibrateOptions& options);

CalibrateSummary Calibrate(const std::vector<PosePair>& poses, const CalibrateOptions& options = {},
                           const std::atomic<bool>* cancel = nullptr,
                           const ProgressFn& progress = {});

}  // namespace ringcal::extrinsic
