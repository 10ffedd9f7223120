#include "pipeline/session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "common/files.h"
#include "common/log.h"

#include "common/version.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/scan_io.h"
#include "lidar/lidar_spot.h"
#include "pipeline/board_pose.h"
#include "pipeline/parameters.h"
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

std::string ToString(PrincipalPoint p) {
  switch (p) {
    case PrincipalPoint::kAuto:
      return "auto";
    case PrincipalPoint::kFree:
      return "free";
    case PrincipalPoint::kCentre:
      return "centre";
    case PrincipalPoint::kGiven:
      return "given";
    case PrincipalPoint::kValue:
      return "value";
  }
  return "auto";
}

std::string PoseState::Verdict() const {
  if (!detected) return "not detected yet";
  if (!load_error.empty()) return load_error;
  if (!lidar.usable) return "lidar: " + lidar.verdict;
  if (!camera.usable) return "camera: " + camera.verdict;
  return "ok";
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
  if (std::string why; !options.Check(&why)) return Status::Error("the options: " + why);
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
    if (s.given_->HasDistortion()) return Status::Error(FileError(k_file, kJointNeedsPinhole));
    s.intrinsics_ = *s.given_;
  } else if (s.model_ == IntrinsicsSource::kGiven) {
    if (!s.given_)
      return Status::Error(FileError(s.dataset_.root,
                                     "no camera intrinsics: the dataset names none "
                                     "(camera.intrinsics) and no --intrinsics FILE was given; "
                                     "use --camera-model two-focal to estimate them from the "
                                     "target"));
    s.intrinsics_ = *s.given_;
  } else {
    if (!s.dataset_.target.IsRing())
      return Status::Error(FileError(
          s.given_ ? k_file : s.dataset_.root,
          "intrinsics from the target (one-focal, two-focal) come from the ring's conics; a "
          "chessboard target needs the camera's intrinsics file (camera.intrinsics, or "
          "--intrinsics FILE; `ringcal intrinsics --chessboard` makes one)"));
    if (s.given_ && s.given_->lens == LensModel::kFisheye)
      return Status::Error(FileError(k_file, kTargetIntrinsicsArePinhole));
    if ((options.principal_point == PrincipalPoint::kGiven) && !s.given_)
      return Status::Error(FileError(s.dataset_.root,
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
  for (PoseState& p : poses_) p = PoseState::Named(p.id);
}

PoseState DetectPose(const Dataset& dataset, const PoseEntry& entry, const Intrinsics* k,
                     const SessionOptions& options) {
  PoseState state = PoseState::Named(entry.id);
  state.detected = true;
  try {
    // Each sensor goes as far as its own files allow: an unreadable image fails the camera side
    // only, an unreadable scan is left out of the pose's lidar side, which fails only when no
    // scan is left.
    auto image = ReadImage(dataset.Resolve(entry.image));
    std::vector<Scan> scans;
    for (const std::string& s : entry.scans) {
      auto scan = ReadScan(dataset.Resolve(s));
      if (scan)
        scans.push_back(std::move(*scan));
      else
        state.unread_scans.push_back(scan.message());
    }
    const std::string no_scan =
        state.unread_scans.empty()
            ? std::string()
            : (entry.scans.size() == 1 ? "" : "none of its scans can be read: ") +
                  state.unread_scans.front();
    if (!dataset.target.IsRing()) {
      // DetectBoardPose needs both; Session::FromDataset has made sure the intrinsics are given.
      if (!image) state.camera.verdict = image.message();
      if (scans.empty()) state.lidar.verdict = no_scan;
      if (image && !scans.empty() && k)
        DetectBoardPose(*image, scans, dataset, entry, *k, options, &state);
      else if (!image && !scans.empty())
        state.lidar.verdict = "not looked for: the board is found with the camera's help";
      return state;
    }
    lidar::LidarDetectionOptions lidar = options.lidar;
    if (const auto& box = dataset.LidarRoiOf(entry)) lidar.roi = lidar::RegionOfInterest::Of(*box);
    if (scans.empty())
      state.lidar.verdict = no_scan;
    else
      state.lidar = lidar::DetectLidarTarget(scans, dataset.target, lidar);
    if (!image) {
      state.camera.verdict = image.message();
      return state;
    }
    CameraDetectionOptions camera = options.camera;
    if (entry.image_roi) {
      const ImageRoi& r = *entry.image_roi;
      camera.segmentation.roi = cv::Rect(r.x, r.y, r.width, r.height);
    }
    state.camera = MeasureCameraRing(*image, k, dataset.target, camera);
    if (k) EstimateCameraPose(*k, dataset.target, &state.camera, camera);
  } catch (const std::exception& e) {
    state.load_error = std::string("internal error while detecting: ") + e.what();
  }
  return state;
}

bool Session::Detect(const std::atomic<bool>* cancel, const ProgressFn& progress) {
  // Poses are independent: one worker a core, each taking the next pose not detected yet.
  std::vector<size_t> todo;
  for (size_t i = 0; i < poses_.size(); ++i)
    if (!poses_[i].detected) todo.push_back(i);
  std::atomic<size_t> next{0}, done{0};
  std::mutex report;
  auto work = [&] {
    for (size_t k = next++; k < todo.size(); k = next++) {
      if (cancel && cancel->load()) return;
      const size_t i = todo[k];
      PoseState state = DetectPose(dataset_, dataset_.poses[i],
                                   IntrinsicsEstimated() ? nullptr : &intrinsics_, options_);
      std::lock_guard<std::mutex> lock(report);
      poses_[i] = std::move(state);
      ++done;
      if (progress)
        progress(
            "detecting pose " + std::to_string(done.load()) + "/" + std::to_string(todo.size()),
            static_cast<double>(done.load()) / todo.size());
    }
  };
  const size_t workers =
      std::min<size_t>(todo.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  const bool cancelled = cancel && cancel->load();
  if (!cancelled && IntrinsicsEstimated() && (!todo.empty() || !estimate_))
    EstimateIntrinsics(progress);
  if (!cancelled && !dataset_.target.IsRing() && !todo.empty()) ChooseBoards(&poses_);
  if (!cancelled && dataset_.target.IsRing() && !todo.empty()) FitForSpot();
  // Each newly detected pose's verdict, once it is final (with estimated intrinsics, only after
  // the estimate gave the camera side its pose).
  for (size_t i : todo) {
    const PoseState& p = poses_[i];
    if (!p.detected) continue;
    for (const std::string& why : p.unread_scans)
      LogWarning("pose '" + p.id + "': a scan is left out: " + why);
    if (p.Usable())
      LogInfo("pose '" + p.id + "': ok");
    else
      LogWarning("pose '" + p.id + "': " + p.Verdict());
  }
  return !cancelled;
}

void Session::FitForSpot() {
  std::vector<lidar::LidarDetection*> detections;
  for (PoseState& p : poses_)
    if (p.detected) detections.push_back(&p.lidar);
  const lidar::SpotEvidence spot = lidar::FitForLidarSpot(detections, dataset_.target.inner_radius);
  hole_shrink_.reset();
  if (!spot.Shows()) return;
  hole_shrink_ = spot.half_angle;
  char text[200];
  std::snprintf(text, sizeof text,
                "the lidar's spot: the hole looks %.1f +- %.1f mrad of its range smaller over %d "
                "poses; the circles are fitted with the radius they show",
                1000 * spot.half_angle, 1000 * spot.sigma, spot.poses);
  LogInfo(text);
}

std::vector<extrinsic::PosePair> Session::UsablePairs() const {
  std::vector<extrinsic::PosePair> pairs;
  // The rings' own intrinsics estimate is uncertain; the camera circles carry that too, for the
  // consistency gate. A file's intrinsics come without a covariance (the solver's
  // camera_scale_sigma stands for them).
  std::optional<Eigen::Matrix4d> k_cov;
  if (IntrinsicsEstimated() && estimate_ && estimate_->ok) k_cov = estimate_->covariance;
  for (const PoseState& p : poses_) {
    if (!p.Usable() || rejected_.count(p.id)) continue;
    if (!dataset_.target.IsRing()) {
      pairs.push_back(BoardPair(p));
      continue;
    }
    extrinsic::PosePair pair =
        extrinsic::CirclePair(p.id, {p.lidar.centre, p.lidar.normal, dataset_.target.inner_radius},
                              {p.camera.centre, p.camera.normal, dataset_.target.inner_radius});
    extrinsic::FeaturePair& f = pair.features.front();
    f.lidar.centre_covariance = p.lidar.centre_covariance;
    f.lidar.normal_covariance = p.lidar.normal_covariance;
    f.camera.centre_covariance = p.camera.centre_covariance;
    f.camera.normal_covariance = p.camera.normal_covariance;
    if (k_cov) SharedCircleCovariance(p, *k_cov, &f.camera);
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
    if (estimate_ && estimate_->ok)
      UseIntrinsics(estimate_->intrinsics);
    else if (given_)
      UseIntrinsics(*given_);
  }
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
    out.summary.message = std::string("internal error in the solver: ") + e.what();
  }
  out.summary.hole_shrink = hole_shrink_;
  if (out.summary.outcome == extrinsic::CalibrateSummary::Outcome::kNotPossible)
    LogWarning("calibration not possible: " + out.summary.message);
  if (out.summary.Refused()) LogWarning("calibration refused: " + out.summary.message);
  if (out.summary.outcome != extrinsic::CalibrateSummary::Outcome::kOk) return out;
  // The pairs the result used, under the intrinsics it was solved with (the joint refinement may
  // have changed them): for the intrinsics' share of the covariance and the accuracy statement.
  pairs = UsablePairs();
  std::vector<extrinsic::PosePair> used;
  for (size_t i = 0; i < pairs.size() && i < out.summary.poses.size(); ++i)
    if (out.summary.poses[i].used) used.push_back(pairs[i]);
  std::optional<Eigen::Matrix4d> k_covariance;
  if (joint_)
    k_covariance = joint_->intrinsics_covariance;
  else if (IntrinsicsEstimated() && estimate_ && estimate_->ok)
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
      *out.summary.covariance += *from_intrinsics;
      if (intrinsics_mm > poses_mm) {
        char text[320];
        std::snprintf(
            text, sizeof text,
            "the intrinsics estimated from the target dominate the uncertainty (%.0f mm of "
            "translation 1-sigma from them, %.0f mm from the poses): a camera file "
            "(ringcal intrinsics --chessboard) would sharpen the result",
            intrinsics_mm, poses_mm);
        out.summary.warnings.push_back(text);
      }
    } else {
      out.summary.warnings.push_back(
          "the 1-sigma leaves out the estimated intrinsics' uncertainty (a pose could not be "
          "taken again with them moved)");
    }
  }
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
      o.used = false;
      o.reason = rejected->second;
    } else if (!p.Usable()) {
      o.used = false;
      o.reason = p.Verdict();
    } else if (solved != out.summary.poses.end()) {
      o.used = solved->used;
      o.reason = solved->reason;
      o.residual_rms = solved->residual_rms;
    }
    r.poses.push_back(o);
  }
  last_result_ = r;
  out.result = r;
  return out;
}

}  // namespace ringcal::pipeline
