#include "extrinsic/calibrate.h"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "extrinsic/calibrate_steps.h"
#include "extrinsic/consensus.h"
#include "extrinsic/consistency.h"
#include "extrinsic/matches.h"

namespace ringcal::extrinsic {

std::string ToString(Method method) {
  switch (method) {
    case Method::kRefine:
      return "refine";
    case Method::kArun:
      return "arun";
    case Method::kIcp:
      return "icp";
  }
  return "refine";
}

std::optional<Method> MethodFromString(const std::string& name) {
  for (Method m : {Method::kRefine, Method::kArun, Method::kIcp})
    if (ToString(m) == name) return m;
  return std::nullopt;
}

namespace {

std::string Cm(double m) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed << 100 * m << " cm";
  return s.str();
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

std::string Ids(const std::vector<PosePair>& all, const std::vector<size_t>& which) {
  std::string s;
  for (size_t i : which) s += (s.empty() ? "" : ", ") + all[i].id;
  return s;
}

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

// Each pose's residual under T, and the weight of those in `active` (the solve's order).
void SetResiduals(const std::vector<PosePair>& all, const std::vector<size_t>& active,
                  const Solved& solved, const CalibrateOptions& o, CalibrateSummary* out) {
  const std::vector<double> rms = PoseResiduals(all, solved.T, o.refine.points_per_circle);
  for (size_t i = 0; i < all.size(); ++i) out->poses[i].residual_rms = rms[i];
  for (size_t k = 0; k < active.size(); ++k) out->poses[active[k]].weight = solved.weight[k];
}

// Why the poses in `active` were refused as a whole.
std::string InconsistentMessage(const std::vector<PosePair>& all, const std::vector<size_t>& active,
                                const std::vector<size_t>& dropped, const ConsistencyTest& t,
                                int min_poses, const CalibrateSummary* out) {
  double sum2 = 0;
  for (size_t i : active) sum2 += std::pow(out->poses[i].residual_rms, 2);
  std::string m = "the poses disagree: the residuals of " + Ids(all, active) + " (RMS " +
                  Cm(std::sqrt(sum2 / static_cast<double>(active.size()))) +
                  ") are beyond what their detections' uncertainty explains (chi-square " +
                  Fixed(t.chi2, 1) + " over " + std::to_string(t.dof) +
                  " degrees of freedom, at most " + Fixed(t.limit, 1) + ")";
  if (!dropped.empty()) m += "; set aside before them: " + Ids(all, dropped);
  m += "; no consistent set of " + std::to_string(min_poses) +
       ": check that each image and its scan were taken together, and each pose's detections";
  if (static_cast<int>(active.size()) > min_poses)
    m += "; with no pose standing out, an error they all share may be the cause: intrinsics "
         "that are not the camera's, a lidar range bias";
  return m;
}

// The consistency gate on the poses the relative test kept. While their residuals are more than
// their detections' uncertainty explains and one pose stands out (PoseOutlier), it is set aside
// and the rest solved again. What is left is tested as a whole (out->consistency, and the
// refusal's text in out->inconsistency); down to min_poses and still failing, it is refused here
// when o.refuse_inconsistent. A larger set that fails with no pose standing out is judged once
// its covariance is known (InconsistencyMatters). False when refused or cancelled.
bool GateConsistency(const std::vector<PosePair>& all, const CalibrateOptions& o,
                     const std::atomic<bool>* cancel, const ProgressFn& progress,
                     std::vector<size_t>* active, Solved* solved, CalibrateSummary* out) {
  std::vector<size_t> dropped;
  for (;;) {
    // Every pose's chi-square once, the test on those in the solve.
    const std::vector<PoseChiSquare> each = PoseChiSquares(all, solved->T, o.camera_scale_sigma);
    for (size_t i = 0; i < all.size(); ++i) {
      out->poses[i].chi2 = each[i].chi2;
      out->poses[i].chi2_dof = each[i].dof;
    }
    std::vector<PoseChiSquare> kept;
    for (size_t i : *active) kept.push_back(each[i]);
    const ConsistencyTest t = TestConsistency(kept);
    out->consistency = t;
    if (!t.tested || t.consistent) return true;
    const std::optional<size_t> outlier = PoseOutlier(kept);
    if (!outlier || static_cast<int>(active->size()) <= o.min_poses) {
      out->inconsistency = InconsistentMessage(all, *active, dropped, t, o.min_poses, out);
      // More than min_poses with none standing out: refused only when it matters, when the
      // 1-sigma scaled by the excess (InconsistencyMatters) is too large.
      if (!o.refuse_inconsistent || static_cast<int>(active->size()) > o.min_poses) return true;
      out->outcome = CalibrateSummary::Outcome::kInconsistent;
      out->code = ReasonCode::kDisagrees;
      out->message = out->inconsistency;
      for (size_t i : *active) out->poses[i].used = false;
      return false;
    }
    const size_t worst = (*active)[*outlier];
    PoseVerdict& v = out->poses[worst];
    v.used = false;
    v.inconsistent = true;
    v.code = ReasonCode::kDisagrees;
    v.reason =
        "its targets disagree with the other poses' beyond the detections' uncertainty "
        "(chi-square " +
        Fixed(each[worst].chi2, 1) + " over " + std::to_string(each[worst].dof) + ", residual " +
        Cm(v.residual_rms) + "): a mismatched image/scan pair or a bad detection";
    dropped.push_back(worst);
    active->erase(std::find(active->begin(), active->end(), worst));
    std::vector<PosePair> in;
    for (size_t i : *active) in.push_back(all[i]);
    *solved = Solve(in, o, cancel, progress);
    if (solved->cancelled) {
      out->outcome = CalibrateSummary::Outcome::kCancelled;
      out->message = "cancelled";
      return false;
    }
    if (!solved->usable) {
      out->code = solved->code;
      out->message = "the solver failed: " + solved->verdict;
      return false;
    }
    SetResiduals(all, *active, *solved, o, out);
  }
}

// Solve, judge every pose, solve again with those kept: a pose set aside or taken back changes the
// median the next pass judges by, and the set settles in one or two passes; the last is kept.
constexpr int kOutlierPasses = 4;
// m: target centres whose offsets from their mean have a largest singular value below this are one
// place seen again and again, far below any pose's noise.
constexpr double kMinCentreSpreadM = 1e-6;

// Calibrate on poses that each hold a feature both sensors measured.
CalibrateSummary CalibrateMeasured(const std::vector<PosePair>& all, const CalibrateOptions& o,
                                   const std::atomic<bool>* cancel, const ProgressFn& progress) {
  CalibrateSummary out;
  for (const PosePair& p : all) {
    PoseVerdict v;
    v.id = p.id;
    out.poses.push_back(v);
  }
  if (std::string why; !o.Check(&why)) {
    out.code = ReasonCode::kBadOptions;
    out.message = "the solver's options: " + why;
    return out;  // kNotPossible
  }
  // The first solve starts from the poses that agree with each other; every pass then judges
  // every pose, those left out included, against the transform of the poses in.
  std::vector<size_t> active = ConsensusSet(all, o.arun, o.consensus);
  if (static_cast<int>(active.size()) < o.min_poses) active.clear();
  if (active.empty())
    for (size_t i = 0; i < all.size(); ++i) active.push_back(i);

  Solved solved;
  for (int pass = 0; pass < kOutlierPasses; ++pass) {
    if (static_cast<int>(active.size()) < o.min_poses) {
      if (static_cast<int>(all.size()) >= o.min_poses) {
        // Enough poses, but those the outlier test kept are too few: they disagree.
        std::vector<size_t> aside;
        for (size_t i = 0; i < all.size(); ++i)
          if (std::find(active.begin(), active.end(), i) == active.end()) aside.push_back(i);
        out.outcome = CalibrateSummary::Outcome::kInconsistent;
        out.code = ReasonCode::kDisagrees;
        out.message = "the poses disagree: " + std::to_string(aside.size()) + " of " +
                      std::to_string(all.size()) + " (" + Ids(all, aside) +
                      ") stand out from the others by their targets' disagreement; no "
                      "consistent set of " +
                      std::to_string(o.min_poses) +
                      ": check that each image and its scan were taken together, and each "
                      "pose's detections";
        for (PoseVerdict& v : out.poses) v.used = false;
        return out;
      }
      out.code = ReasonCode::kTooFewPoses;
      out.message = "only " + std::to_string(active.size()) + " usable pose" +
                    (active.size() == 1 ? "" : "s") + " (" + std::to_string(o.min_poses) +
                    " needed, " + std::to_string(o.recommended_poses) +
                    " recommended): add poses seen by both sensors";
      return out;
    }
    std::vector<PosePair> poses;
    for (size_t i : active) poses.push_back(all[i]);
    // Degenerate spreads: centres (nearly) on one line leave a rotation about it free.
    std::vector<Eigen::Vector3d> centres;
    for (const PosePair& p : poses)
      for (const FeaturePair& f : p.features) centres.push_back(f.lidar.centre);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& c : centres) mean += c / static_cast<double>(centres.size());
    Eigen::MatrixXd centred(3, centres.size());
    for (size_t k = 0; k < centres.size(); ++k)
      centred.col(static_cast<Eigen::Index>(k)) = centres[k] - mean;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
    const Eigen::VectorXd sv = svd.singularValues();
    if (sv(0) < kMinCentreSpreadM || sv(1) < o.min_spread_ratio * sv(0)) {
      out.code = ReasonCode::kDegenerate;
      out.message =
          "the target centres lie almost on one line: add poses at other heights and "
          "distances, and across the field of view";
      return out;
    }
    solved = Solve(poses, o, cancel, progress);
    if (solved.cancelled) {
      out.outcome = CalibrateSummary::Outcome::kCancelled;
      out.message = "cancelled";
      return out;
    }
    if (!solved.usable) {
      out.code = solved.code;
      out.message = "the solver failed: " + solved.verdict;
      return out;
    }
    // Poses whose circles disagree with the rest: a mismatched pair or a bad detection. The test
    // is on each pose's own residual, since two exchanged images barely move the result; its
    // scale comes from the poses in the solve.
    const double med = Median(solved.rms);
    std::vector<double> dev;
    for (double r : solved.rms) dev.push_back(std::abs(r - med));
    const double mad = 1.4826 * Median(dev);
    const double limit =
        std::max({o.outlier_factor * med, med + o.outlier_mads * mad, o.outlier_floor});
    std::vector<double> rms(all.size(), 0.0), weight(all.size(), 0.0);
    std::vector<bool> in(all.size(), false);
    for (size_t k = 0; k < active.size(); ++k) {
      rms[active[k]] = solved.rms[k];
      weight[active[k]] = solved.weight[k];
      in[active[k]] = true;
    }
    std::vector<PosePair> left_out;
    std::vector<size_t> left_out_index;
    for (size_t i = 0; i < all.size(); ++i)
      if (!in[i]) left_out.push_back(all[i]), left_out_index.push_back(i);
    const std::vector<double> outside =
        PoseResiduals(left_out, solved.T, o.refine.points_per_circle);
    for (size_t k = 0; k < left_out.size(); ++k) rms[left_out_index[k]] = outside[k];
    std::vector<size_t> keep;
    for (size_t i = 0; i < all.size(); ++i)
      if (rms[i] <= limit) keep.push_back(i);
    const bool settled = keep == active || pass == kOutlierPasses - 1;
    if (!settled) {
      active = keep;
      continue;
    }
    for (size_t i = 0; i < all.size(); ++i) {
      PoseVerdict& v = out.poses[i];
      v.residual_rms = rms[i];
      v.weight = weight[i];
      v.used = in[i];  // the poses of the last solve (those within the limit once settled)
      v.reason.clear();
      v.code = in[i] ? ReasonCode::kOk : ReasonCode::kDisagrees;
      if (!in[i])
        v.reason = "camera and lidar targets disagree by " + Cm(rms[i]) + " (median pose " +
                   Cm(med) + "): a mismatched image/scan pair or a bad detection";
    }
    break;
  }
  if (!GateConsistency(all, o, cancel, progress, &active, &solved, &out)) return out;

  std::vector<PosePair> used;
  for (size_t i : active) used.push_back(all[i]);
  out.T_camera_lidar = solved.T;
  out.initial_guess = solved.initial;
  out.rounds = solved.rounds;
  Eigen::Matrix<double, 6, 6> cov;
  if (ExtrinsicCovariance(used, solved.T, solved.weight, o.camera_scale_sigma, &cov, o.refine))
    out.covariance = cov;
  if (!out.consistency.consistent) {
    if (o.refuse_inconsistent && InconsistencyMatters(out, o)) {
      out.outcome = CalibrateSummary::Outcome::kInconsistent;
      out.code = ReasonCode::kDisagrees;
      out.message = out.inconsistency;
      for (PoseVerdict& v : out.poses) v.used = false;
      return out;
    }
    const ConsistencyTest& t = out.consistency;
    out.Warn(
        ReasonCode::kDisagrees,
        "the poses' residuals are beyond what their detections' uncertainty explains "
        "(chi-square " +
            Fixed(t.chi2, 1) + " over " + std::to_string(t.dof) + " degrees of freedom, at most " +
            Fixed(t.limit, 1) +
            "), with no pose standing out: the 1-sigma is widened for it (the centres' and the "
            "normals' covariances each scaled by their residuals); an error they all share may be "
            "the cause (intrinsics that are not the camera's, a lidar range bias)");
  }
  bool edges = false;
  for (const PosePair& p : used)
    for (const FeaturePair& f : p.features) edges = edges || !f.lidar.edges.empty();
  if (edges) out.edge_offset = EdgeOffset(used, solved.T);
  double sum2 = 0;
  for (double r : solved.rms) sum2 += r * r;
  out.residual_rms = std::sqrt(sum2 / std::max<size_t>(1, solved.rms.size()));
  if (static_cast<int>(used.size()) < o.recommended_poses) {
    std::string w = "only " + std::to_string(used.size()) + " poses used; " +
                    std::to_string(o.recommended_poses) +
                    " or more are recommended: with fewer, a pose that is off is "
                    "hard to tell from the rest and the 1-sigma rests on few residuals";
    if (o.leave_one_out && used.size() <= static_cast<size_t>(o.min_poses))
      w += "; no pose's influence could be checked (leaving one out needs " +
           std::to_string(o.min_poses + 1) + " poses)";
    out.Warn(ReasonCode::kTooFewPoses, w);
  }

  if (!LeaveOneOut(used, active, solved, o, cancel, progress, &out)) return out;  // cancelled
  out.outcome = CalibrateSummary::Outcome::kOk;
  out.code = ReasonCode::kOk;
  return out;
}

}  // namespace

bool InconsistencyMatters(const CalibrateSummary& s, const CalibrateOptions& o) {
  if (!(o.max_translation_sigma > 0)) return false;  // no limit: the 1-sigma says it
  if (!s.covariance) return true;
  return std::sqrt(s.covariance->bottomRightCorner<3, 3>().trace()) > o.max_translation_sigma;
}

CalibrateSummary Calibrate(const std::vector<PosePair>& all, const CalibrateOptions& o,
                           const std::atomic<bool>* cancel, const ProgressFn& progress) {
  // A pose whose sensors share no feature of the target (their ids differ) constrains nothing:
  // it is set aside by name, and the rest solved.
  std::vector<PosePair> measured;
  for (const PosePair& p : all)
    if (!p.features.empty()) measured.push_back(p);
  if (measured.size() == all.size()) return CalibrateMeasured(all, o, cancel, progress);
  CalibrateSummary out = CalibrateMeasured(measured, o, cancel, progress);
  std::vector<PoseVerdict> verdicts;
  size_t next = 0;
  for (const PosePair& p : all) {
    if (!p.features.empty()) {
      verdicts.push_back(out.poses[next++]);
      continue;
    }
    PoseVerdict v;
    v.id = p.id;
    v.Refuse(ReasonCode::kNoCommonFeature,
             "the lidar and the camera measured no feature of the target in common");
    verdicts.push_back(v);
  }
  out.poses = std::move(verdicts);
  return out;
}

}  // namespace ringcal::extrinsic
