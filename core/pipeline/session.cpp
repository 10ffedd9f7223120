#include "pipeline/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "common/files.h"
#include "common/log.h"
#include "common/version.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "pipeline/board_pose.h"
#include "pipeline/parameters.h"
#include "pipeline/ring_pair.h"
#include "pipeline/summary_text.h"

namespace ringcal::pipeline {

namespace {
// Why a fisheye's intrinsics are not estimated from the target (paper IV: the image of the
// absolute conic needs a pinhole's projection).
constexpr const char* kTargetIntrinsicsArePinhole =
    "the camera has a fisheye lens, and intrinsics from the target (one-focal, two-focal) model "
    "a pinhole only: calibrate the lens with `ringcal intrinsics --lens fisheye` and use "
    "--camera-model given";
// Why a file's intrinsics with distortion are not refined with the lidar.
constexpr const char* kJointNeedsPinhole =
    "the joint refinement with the lidar (--camera-model joint) takes a pinhole camera without "
    "distortion, and this intrinsics file has distortion: use --camera-model given";
}  // namespace

PoseState::Reason PoseState::FirstReason() const {
  if (!detected) return {"not detected yet", ReasonCode::kNotDetected, ""};
  if (!load_error.empty()) return {load_error, ReasonCode::kUnreadable, ""};
  if (!lidar.usable) return {"lidar: " + lidar.verdict, lidar.code, "lidar"};
  if (!camera.usable) return {"camera: " + camera.verdict, camera.code, "camera"};
  return {"ok", ReasonCode::kOk, ""};
}

StatusOr<Session> Session::Open(const std::filesystem::path& path,
                                const std::filesystem::path& intrinsics_file,
                                const SessionOptions& options, std::vector<std::string>* warnings) {
  auto dataset = OpenDataset(path, warnings);
  if (!dataset) return dataset.status();
  return FromDataset(std::move(*dataset), intrinsics_file, options);
}

StatusOr<Session> Session::FromDataset(Dataset dataset,
                                       const std::filesystem::path& intrinsics_file,
                                       const SessionOptions& options) {
  if (std::string why; !options.Check(&why))
    return Status::Error(StatusCode::kBadValue, "the options: " + why);
  Session s;
  s.dataset_ = std::move(dataset);
  s.options_ = options;
  std::filesystem::path k_file = intrinsics_file;
  if (k_file.empty() && !s.dataset_.camera.intrinsics.empty())
    k_file = s.dataset_.Resolve(s.dataset_.camera.intrinsics);
  if (!k_file.empty()) {
    auto k = ReadIntrinsics(k_file);
    if (!k) return k.status();
    s.given_ = *k;
    s.intrinsics_file_ = k_file;
  }
  s.model_ =
      options.camera_model.value_or(s.given_ ? IntrinsicsSource::kGiven : IntrinsicsSource::kJoint);
  s.joint_asked_ = options.camera_model == IntrinsicsSource::kJoint;
  if (s.model_ == IntrinsicsSource::kJoint && s.given_) {
    // The file's intrinsics are the joint refinement's start; it refines a pinhole without
    // distortion (the edge points' ideal pixels are then the image's).
    if (s.given_->HasDistortion())
      return Status::Error(StatusCode::kUnsupported, FileError(k_file, kJointNeedsPinhole));
    s.intrinsics_ = *s.given_;
  } else if (s.model_ == IntrinsicsSource::kGiven) {
    if (!s.given_)
      return Status::Error(StatusCode::kNotFound,
                           FileError(s.dataset_.root,
                                     "no camera intrinsics: the dataset names none "
                                     "(camera.intrinsics) and no --intrinsics FILE was given; "
                                     "use --camera-model two-focal to estimate them from the "
                                     "target"));
    s.intrinsics_ = *s.given_;
  } else {
    if (!s.dataset_.target.IsRing())
      return Status::Error(
          StatusCode::kUnsupported,
          FileError(
              s.given_ ? k_file : s.dataset_.root,
              "intrinsics from the target (one-focal, two-focal) come from the ring's conics; a "
              "chessboard target needs the camera's intrinsics file (camera.intrinsics, or "
              "--intrinsics FILE; `ringcal intrinsics --chessboard` makes one)"));
    if (s.given_ && s.given_->lens == LensModel::kFisheye)
      return Status::Error(StatusCode::kUnsupported,
                           FileError(k_file, kTargetIntrinsicsArePinhole));
    if ((options.principal_point == PrincipalPoint::kGiven) && !s.given_)
      return Status::Error(StatusCode::kNotFound,
                           FileError(s.dataset_.root,
                                     "--principal-point given: no intrinsics file to take it "
                                     "from (camera.intrinsics or --intrinsics FILE)"));
    s.intrinsics_.image_width = s.dataset_.camera.image_width.value_or(0);
    s.intrinsics_.image_height = s.dataset_.camera.image_height.value_or(0);
    if (s.given_ && s.intrinsics_.image_width == 0) {
      s.intrinsics_.image_width = s.given_->image_width;
      s.intrinsics_.image_height = s.given_->image_height;
    }
  }
  for (const PoseEntry& p : s.dataset_.poses) s.poses_.push_back(PoseState::Named(p.id));
  return s;
}

std::vector<std::filesystem::path> Session::InputFiles() const {
  std::vector<std::filesystem::path> files = dataset_.Files();
  if (!intrinsics_file_.empty()) files.push_back(intrinsics_file_);
  return files;
}

bool Session::Reject(const std::string& id, const std::string& reason) {
  if (!dataset_.FindPose(id)) return false;
  rejected_[id] = reason;
  return true;
}

bool Session::Accept(const std::string& id) {
  return rejected_.erase(id) > 0;
}

bool Session::EditPose(const std::string& id, const std::function<void(PoseEntry*)>& edit) {
  for (size_t i = 0; i < poses_.size(); ++i) {
    if (dataset_.poses[i].id != id) continue;
    edit(&dataset_.poses[i]);
    poses_[i] = PoseState::Named(id);  // detected again by the next Detect
    estimate_.reset();                 // which estimates the intrinsics again, if estimated
    return true;
  }
  return false;
}

bool Session::SetImageRoi(const std::string& id, const std::optional<ImageRoi>& roi) {
  return EditPose(id, [&](PoseEntry* p) { p->image_roi = roi; });
}

bool Session::SetLidarRoi(const std::string& id, const std::optional<LidarBox>& box) {
  return EditPose(id, [&](PoseEntry* p) { p->lidar_roi = box; });
}

void Session::SetSolveOptions(const SessionOptions& options) {
  for (const Parameter& p : Parameters())
    if (p.effect == ParameterEffect::kSolve) p.put(p.get(options), &options_);
}

void Session::SetOptions(const SessionOptions& options) {
  options_ = options;
  joint_asked_ = options.camera_model == IntrinsicsSource::kJoint;
  if (options.camera_model == IntrinsicsSource::kJoint && given_ && given_->HasDistortion())
    LogWarning(std::string("the intrinsics stay given: ") + kJointNeedsPinhole);
  else if (options.camera_model && *options.camera_model != IntrinsicsSource::kGiven && given_ &&
           given_->lens == LensModel::kFisheye)
    LogWarning(std::string("the intrinsics stay given: ") + kTargetIntrinsicsArePinhole);
  else if (options.camera_model && (*options.camera_model != IntrinsicsSource::kGiven || given_))
    model_ = *options.camera_model;
  else if (options.camera_model)
    LogWarning(
        "camera model 'given' needs an intrinsics file, and this dataset names none: the "
        "intrinsics stay " +
        ToString(model_) + ", from the target");
  if ((model_ == IntrinsicsSource::kGiven || model_ == IntrinsicsSource::kJoint) && given_)
    intrinsics_ = *given_;
  estimate_.reset();
  joint_.reset();
  corner_refit_.reset();
  for (PoseState& p : poses_) p = PoseState::Named(p.id);
}

std::vector<extrinsic::PosePair> Session::UsablePairs() const {
  std::vector<extrinsic::PosePair> pairs;
  // Estimated intrinsics are uncertain; the camera circles carry that too, for the consistency
  // gate: the joint refinement's covariance once it is used, else the rings' own. A file's
  // intrinsics come without a covariance (the solver's camera_scale_sigma stands for them).
  std::optional<Eigen::Matrix4d> k_cov;
  bool one_focal = model_ == IntrinsicsSource::kOneFocal;
  if (joint_) {
    k_cov = joint_->intrinsics_covariance;
    one_focal = options_.joint_one_focal;
  } else if (IntrinsicsEstimated() && estimate_ && estimate_->usable) {
    k_cov = estimate_->covariance;
  }
  for (const PoseState& p : poses_) {
    if (!p.Usable() || rejected_.count(p.id)) continue;
    if (!dataset_.target.IsRing()) {
      pairs.push_back(BoardPair(p));
      continue;
    }
    extrinsic::PosePair pair = RingPair(p.id, p.lidar, p.camera, dataset_.target.inner_radius);
    if (k_cov)
      AddIntrinsicsShare(p.camera, intrinsics_, *k_cov, one_focal, dataset_.target, options_.camera,
                         &pair.features.front().camera);
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

Session::SolveOutcome Session::Solve(const std::atomic<bool>* cancel, const ProgressFn& progress) {
  SolveOutcome out;
  if (!Detect(cancel, progress)) {
    out.summary.outcome = extrinsic::CalibrateSummary::Outcome::kCancelled;
    out.summary.message = "cancelled";
    return out;
  }
  if (joint_) {  // every solve starts from the same intrinsics: the rings' (or the file's)
    joint_.reset();
    if (estimate_ && estimate_->usable)
      UseIntrinsics(estimate_->intrinsics);
    else if (given_)
      UseIntrinsics(*given_);
  }
  // A chessboard's camera file, with the model left to ringcal, is tested on the corners of the
  // poses this solve takes.
  const std::string refit =
      !dataset_.target.IsRing() && given_ && !options_.camera_model ? TestFileOnCorners() : "";
  std::vector<extrinsic::PosePair> pairs = UsablePairs();
  try {
    // The consistency gate refuses after the joint refinement, which can remove an intrinsics
    // error every pose shares (below).
    extrinsic::CalibrateOptions solver = options_.solver;
    solver.refuse_inconsistent = false;
    out.summary = extrinsic::Calibrate(pairs, solver, cancel, progress);
    if (model_ == IntrinsicsSource::kJoint && dataset_.target.IsRing() &&
        out.summary.outcome == extrinsic::CalibrateSummary::Outcome::kOk)
      RefineWithLidar(&out, cancel, progress);
  } catch (const std::exception& e) {
    out.summary.outcome = extrinsic::CalibrateSummary::Outcome::kNotPossible;
    out.summary.code = ReasonCode::kNotConverged;
    out.summary.message = std::string("internal error in the solver: ") + e.what();
  }
  out.summary.hole_shrink = hole_shrink_;
  if (out.summary.outcome == extrinsic::CalibrateSummary::Outcome::kNotPossible)
    LogWarning("calibration not possible: " + out.summary.message);
  if (out.summary.Refused()) LogWarning("calibration refused: " + out.summary.message);
  if (out.summary.outcome != extrinsic::CalibrateSummary::Outcome::kOk) return out;
  // The pairs the result used, under the intrinsics it was solved with: for the intrinsics' share
  // of the covariance and the accuracy statement. Only the joint refinement changes them (and it
  // sets joint_ when it does); the pairs are taken again then only, as each pose's shared
  // covariance costs eight camera poses.
  if (joint_) pairs = UsablePairs();
  std::vector<extrinsic::PosePair> used;
  for (size_t i = 0; i < pairs.size() && i < out.summary.poses.size(); ++i)
    if (out.summary.poses[i].used) used.push_back(pairs[i]);
  std::optional<Eigen::Matrix4d> k_covariance;
  if (joint_)
    k_covariance = joint_->intrinsics_covariance;
  else if (IntrinsicsEstimated() && estimate_ && estimate_->usable)
    k_covariance = estimate_->covariance;
  if (k_covariance && out.summary.covariance) {
    // The poses' residuals cannot show an error of the intrinsics every pose shares.
    const auto from_intrinsics =
        IntrinsicsCovariance(used, out.summary.T_camera_lidar, *k_covariance);
    if (from_intrinsics) {
      const double poses_mm =
          1000 * std::sqrt(out.summary.covariance->bottomRightCorner<3, 3>().trace());
      const double intrinsics_mm =
          1000 * std::sqrt(from_intrinsics->bottomRightCorner<3, 3>().trace());
      if (!joint_) *out.summary.covariance += *from_intrinsics;
      if (intrinsics_mm > poses_mm) {
        char text[320];
        std::snprintf(
            text, sizeof text,
            "the intrinsics estimated from the target dominate the uncertainty (%.0f mm of "
            "translation 1-sigma from them, %.0f mm from the poses): a camera file "
            "(ringcal intrinsics --chessboard) would sharpen the result",
            intrinsics_mm, poses_mm);
        out.summary.Warn(ReasonCode::kIntrinsicsDominate, text);
      }
    } else if (!joint_) {
      out.summary.Warn(
          ReasonCode::kUncertaintyIncomplete,
          "the 1-sigma leaves out the estimated intrinsics' uncertainty (a pose could not be "
          "taken again with them moved)");
    }
  }
  corner_share_sigma_ = 0;
  if (CornersRefitUsed() && out.summary.covariance) {
    if (const auto share = CornerIntrinsicsCovariance(used, out.summary.T_camera_lidar)) {
      const double poses = std::sqrt(out.summary.covariance->bottomRightCorner<3, 3>().trace());
      corner_share_sigma_ = std::sqrt(share->bottomRightCorner<3, 3>().trace());
      *out.summary.covariance += *share;
      if (corner_share_sigma_ > poses) {
        char text[320];
        std::snprintf(text, sizeof text,
                      "the intrinsics refitted on the corners dominate the uncertainty (%.0f mm of "
                      "translation 1-sigma from them, %.0f mm from the poses): a camera file that "
                      "fits (ringcal intrinsics, on more views tilted and across the image) would "
                      "sharpen the result",
                      1000 * corner_share_sigma_, 1000 * poses);
        out.summary.Warn(ReasonCode::kIntrinsicsDominate, text);
      }
    } else {
      out.summary.Warn(
          ReasonCode::kUncertaintyIncomplete,
          "the 1-sigma leaves out the refitted intrinsics' uncertainty (a pose's board could not "
          "be fitted again with them moved)");
    }
  }
  if (!refit.empty()) out.summary.Warn(ReasonCode::kIntrinsicsFileRefuted, refit, true);
  // The joint problem's covariance is over the intrinsics, the transform and every pose's circle
  // at once: its transform's part holds the intrinsics' share and their correlation with the
  // poses', which the sum of the two shares above leaves out (ringcal_bench_joint: spread over
  // the summed 1-sigma up to 2.6 on the rotation about x, over the joint's 0.9-1.1).
  if (joint_) out.summary.covariance = joint_->covariance;
  if (RefuseInconsistent(&out.summary)) return out;
  Assess(used, &out.summary);  // a result too uncertain to use is told which pose would help
  if (RefuseUncertain(&out.summary)) return out;
  LogInfo(SolvedLine(out.summary));
  for (const std::string& w : out.summary.warnings) LogWarning(w);  // the log dock shows them whole

  CalibrationResult r;
  r.T_camera_lidar = out.summary.T_camera_lidar;
  r.covariance = out.summary.covariance;
  r.intrinsics = intrinsics_;
  r.camera_model = UsedModel();
  if (k_covariance) r.intrinsics_sigma = k_covariance->diagonal().cwiseMax(0.0).cwiseSqrt().eval();
  if (joint_ && intrinsics_.distortion.size() >= 2) r.distortion_sigma = joint_->distortion_sigma;
  if (CornersRefitUsed()) {
    const Eigen::VectorXd sigma = corner_refit_->covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    r.intrinsics_sigma = sigma.head<4>();
    if (sigma.size() >= 6) r.distortion_sigma = sigma.segment<2>(4);
  }
  r.residual_rms = out.summary.residual_rms;
  r.accuracy = out.summary.accuracy;
  r.parameters = ParameterSettings(options_);
  r.created = NowIso8601();
  r.software = kSoftware;
  for (const PoseState& p : poses_) {
    PoseOutcome o;
    o.id = p.id;
    const auto rejected = rejected_.find(p.id);
    const auto solved = std::find_if(out.summary.poses.begin(), out.summary.poses.end(),
                                     [&](const extrinsic::PoseVerdict& v) { return v.id == p.id; });
    if (rejected != rejected_.end()) {
      o.Refuse(ReasonCode::kRejectedByOperator, rejected->second);
    } else if (!p.Usable()) {
      const PoseState::Reason why = p.FirstReason();
      o.Refuse(why.code, why.words, why.side);
    } else if (solved != out.summary.poses.end()) {
      o = *solved;  // the solve's verdict, as the result file keeps it
    }
    r.poses.push_back(o);
  }
  last_result_ = r;
  out.result = r;
  return out;
}

}  // namespace ringcal::pipeline
