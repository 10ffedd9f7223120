// Session, `--camera-model joint`: after the first solve, the camera intrinsics refined together
// with the transform on the lidar's circles (extrinsic/joint_refine.h), and the transform solved
// again with them, when the evidence supports it.
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>

#include "common/log.h"
#include "extrinsic/refine.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

namespace {

// The level of Hausman's test below which the lidar's circles are taken to disagree with the
// rings' intrinsics (a lidar range bias, pose pairs that do not belong together, a board whose
// radii are not the manifest's): one set in a thousand of consistent data is refused by it.
constexpr double kJointTestLevel = 0.001;

std::string Sigmas(const extrinsic::JointResult& j) {
  const Intrinsics& k = j.intrinsics;
  const Eigen::Vector4d& sigma = j.intrinsics_sigma;
  char text[260];
  int n = std::snprintf(text, sizeof text,
                        "fx %.2f +- %.2f, fy %.2f +- %.2f, cx %.2f +- %.2f, cy %.2f +- %.2f", k.fx,
                        sigma(0), k.fy, sigma(1), k.cx, sigma(2), k.cy, sigma(3));
  if (k.distortion.size() >= 2 && n > 0 && n < static_cast<int>(sizeof text))
    std::snprintf(text + n, sizeof text - n, ", k1 %.4f +- %.4f, k2 %.4f +- %.4f", k.distortion[0],
                  j.distortion_sigma(0), k.distortion[1], j.distortion_sigma(1));
  return text;
}

}  // namespace

IntrinsicsSource Session::UsedModel() const {
  if (CornersRefitUsed()) return IntrinsicsSource::kCorners;
  if (model_ != IntrinsicsSource::kJoint) return model_;
  if (joint_) return IntrinsicsSource::kJoint;
  return given_ ? IntrinsicsSource::kGiven : IntrinsicsSource::kTwoFocal;
}

void Session::RefineWithLidar(SolveOutcome* out, const std::atomic<bool>* cancel,
                              const ProgressFn& progress) {
  // Not used: the rings-only (or the file's) intrinsics stay; the user hears why, as a warning
  // when they asked for `joint`, in the log when it was the default's choice.
  auto keep = [&](const std::string& why) {
    const std::string text = "the intrinsics were not refined with the lidar's circles: " + why;
    if (joint_asked_)
      out->summary.Warn(ReasonCode::kIntrinsicsNotRefined, text);
    else
      LogInfo(text);
  };
  const std::vector<extrinsic::PosePair> pairs = UsablePairs();
  std::vector<extrinsic::JointPose> joint_poses;
  for (size_t i = 0; i < pairs.size() && i < out->summary.poses.size(); ++i) {
    if (!out->summary.poses[i].used) continue;
    for (const PoseState& p : poses_) {
      if (p.id != pairs[i].id) continue;
      extrinsic::JointPose j;
      j.view = {p.id, p.camera.outer, p.camera.inner, p.camera.outer_ideal, p.camera.inner_ideal};
      j.lidar_centre = p.lidar.centre;
      j.lidar_normal = p.lidar.normal;
      j.lidar_centre_covariance = p.lidar.centre_covariance;
      j.lidar_normal_covariance = p.lidar.normal_covariance;
      joint_poses.push_back(j);
    }
  }
  if (static_cast<int>(joint_poses.size()) < extrinsic::kMinJointPoses) {
    keep("it needs " + std::to_string(extrinsic::kMinJointPoses) + " used poses or more, " +
         std::to_string(joint_poses.size()) + " used");
    return;
  }
  if (progress) progress("refining the intrinsics with the lidar's circles", 0.95);
  extrinsic::JointOptions o;
  o.principal_point_held = IntrinsicsEstimated() ? HeldPrincipalPoint().has_value() : false;
  o.one_focal = options_.joint_one_focal;
  // A file's camera keeps the file's lens: its distortion is not estimated again.
  o.radial_terms = IntrinsicsEstimated() ? options_.joint_radial_terms : 0;
  if (!IntrinsicsEstimated() && options_.joint_radial_terms > 0)
    LogInfo(
        "the joint refinement keeps the intrinsics file's distortion (joint_distortion is "
        "for a camera without a file)");
  o.outer_radius = dataset_.target.outer_radius;
  o.inner_radius = dataset_.target.inner_radius;
  const Intrinsics start = intrinsics_;
  const extrinsic::JointResult j =
      extrinsic::RefineIntrinsicsWithLidar(joint_poses, start, out->summary.T_camera_lidar, o);
  if (!j.usable) return keep(j.verdict);
  if (cancel && cancel->load()) return;
  auto limit = [](int dof) {
    return boost::math::quantile(
        boost::math::complement(boost::math::chi_squared(dof), kJointTestLevel));
  };
  char text[640];
  std::string refuted;  // the file's intrinsics, when the lidar's circles refute them
  if (IntrinsicsEstimated()) {
    // Does the lidar agree with the rings' estimate? Hausman's test.
    if (!estimate_ || !estimate_->usable) return keep("no estimate from the rings to start from");
    // With the distortion refined the two estimates are of different cameras (the rings' has
    // none, so is not consistent under a distorting lens) and the test does not apply: the
    // solve's consistency gate below still refuses poses that disagree.
    int dof = 0;
    const double h = extrinsic::HausmanStatistic(estimate_->intrinsics, estimate_->covariance,
                                                 j.intrinsics, j.intrinsics_covariance, &dof);
    if (o.radial_terms > 0)
      LogInfo(
          "Hausman's test of the lidar against the rings' intrinsics is not made: the joint "
          "refinement estimates a distortion the rings' estimate has not");
    else if (dof > 0 && h > limit(dof)) {
      std::snprintf(text, sizeof text,
                    "the lidar's circles disagree with the rings' intrinsics (Hausman's "
                    "statistic %.1f over %d intrinsics, above %.1f): a lidar range bias, pose "
                    "pairs that do not belong together, or ring radii not the board's; the "
                    "intrinsics from the rings alone are kept (refined: %s)",
                    h, dof, limit(dof), Sigmas(j).c_str());
      return keep(text);
    }
  } else {
    // The file's intrinsics stay unless the lidar's circles refute them: taken as exact, their
    // difference from the joint estimate has the joint's covariance.
    const Eigen::Vector4d d(j.intrinsics.fx - start.fx, j.intrinsics.fy - start.fy,
                            j.intrinsics.cx - start.cx, j.intrinsics.cy - start.cy);
    int dof = 0;
    const double s = extrinsic::DifferenceStatistic(d, j.intrinsics_covariance, &dof);
    if (dof == 0 || s <= limit(dof)) {
      std::snprintf(text, sizeof text,
                    "the lidar's circles agree with the intrinsics file (statistic %.1f over %d "
                    "intrinsics, at most %.1f): its intrinsics are kept (refined: %s)",
                    s, dof, dof > 0 ? limit(dof) : 0.0, Sigmas(j).c_str());
      LogInfo(text);
      return;
    }
    std::snprintf(text, sizeof text,
                  "the intrinsics file disagrees with the lidar's circles (statistic %.1f over "
                  "%d intrinsics, above %.1f): the intrinsics refined with them are used, %s",
                  s, dof, limit(dof), Sigmas(j).c_str());
    refuted = text;
  }
  UseIntrinsics(j.intrinsics);
  joint_ = j;  // the pairs' shared covariance is the joint estimate's from here
  const std::vector<extrinsic::PosePair> again = UsablePairs();
  extrinsic::CalibrateOptions solver = options_.solver;
  solver.refuse_inconsistent = false;  // Session::Solve decides on the final solve
  extrinsic::CalibrateSummary solved = extrinsic::Calibrate(again, solver, cancel, {});
  if (solved.outcome != extrinsic::CalibrateSummary::Outcome::kOk) {
    joint_.reset();
    UseIntrinsics(start);
    return keep("the transform could not be solved again with them: " + solved.message);
  }
  // The transform is the joint problem's own: it weighs each pose by its circles' noise (a far
  // ring's camera depth is the least certain), which the point-matching refinement does not; the
  // solve with the refined intrinsics gives the verdicts, the outlier flags, the leave-one-out
  // shifts and the poses' part of the covariance. Its residuals are taken at the joint transform.
  solved.T_camera_lidar = j.T_camera_lidar;
  std::vector<extrinsic::PosePair> used_pairs;
  for (size_t i = 0; i < again.size() && i < solved.poses.size(); ++i)
    if (solved.poses[i].used) used_pairs.push_back(again[i]);
  solved.consistency =
      extrinsic::TestConsistency(used_pairs, j.T_camera_lidar, options_.solver.camera_scale_sigma);
  const std::vector<double> rms =
      extrinsic::PoseResiduals(again, j.T_camera_lidar, options_.solver.refine.points_per_circle);
  double sum2 = 0;
  int used = 0;
  for (size_t i = 0; i < rms.size() && i < solved.poses.size(); ++i) {
    solved.poses[i].residual_rms = rms[i];
    if (solved.poses[i].used) sum2 += rms[i] * rms[i], ++used;
  }
  solved.residual_rms = std::sqrt(sum2 / std::max(1, used));
  out->summary = std::move(solved);
  if (!refuted.empty()) out->summary.Warn(ReasonCode::kIntrinsicsFileRefuted, refuted, true);
  std::snprintf(text, sizeof text,
                "camera intrinsics refined with the lidar's circles of %d poses: %s (edge RMS "
                "%.2f px, the lidar's residuals %.2f times its fit's 1-sigma)",
                j.poses, Sigmas(j).c_str(), j.edge_rms_px, j.lidar_scale);
  LogInfo(text);
}

}  // namespace ringcal::pipeline
