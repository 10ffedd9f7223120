// Session: what the CLI and the workbench both drive. It holds the dataset, the camera
// intrinsics, each pose's detections (computed once and cached), the operator's accept/reject
// flags and the last result. Long work (detection, solving) takes a cancel flag and reports
// progress; tests run it synchronously, the workbench on a worker thread.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera_detector.h"
#include "camera/chessboard_pose.h"
#include "camera/corner_calibration.h"
#include "camera/intrinsics.h"
#include "camera/target_intrinsics.h"
#include "common/progress.h"
#include "common/status.h"
#include "domain/result.h"
#include "extrinsic/calibrate.h"
#include "extrinsic/joint_refine.h"
#include "io/dataset.h"
#include "lidar/lidar_detector.h"
#include "lidar/plain_board.h"

namespace ringcal::pipeline {

struct PoseState {
  static PoseState Named(const std::string& id) {
    PoseState s;
    s.id = id;
    return s;
  }
  std::string id;
  bool detected = false;
  std::string load_error;  // the detection itself failed: the pose is failed, the rest goes on
  // The pose's scans that cannot be read, each with why: left out of its lidar side (an
  // unreadable image fails its camera side, camera.verdict saying why).
  std::vector<std::string> unread_scans;
  // What each sensor found: for the ring its hole's circle; for a chessboard the board's centre,
  // normal and points (lidar: the chosen candidate's), with the details below.
  lidar::LidarDetection lidar;
  CameraDetection camera;
  ChessboardCameraDetection board_camera;                    // a chessboard target's
  std::vector<lidar::PlainBoardDetection> board_candidates;  // likeliest first
  int board_choice = -1;  // which candidate is the board (ChooseBoards), -1: none
  bool Usable() const { return detected && load_error.empty() && lidar.usable && camera.usable; }
  // The first reason the pose cannot be used, in words and as a code, and which sensor gave it.
  struct Reason {
    std::string words;  // "ok" when usable
    ReasonCode code;
    std::string side;  // "camera", "lidar", or ""
  };
  Reason FirstReason() const;
  std::string Verdict() const { return FirstReason().words; }
  ReasonCode Code() const { return FirstReason().code; }
  std::string Side() const { return FirstReason().side; }
};

// With intrinsics estimated from the target: where the principal point comes from.
enum class PrincipalPoint {
  kAuto,    // the intrinsics file's when there is one, else estimated
  kFree,    // estimated
  kCentre,  // held at the image centre
  kGiven,   // held at the intrinsics file's
  kValue,   // held at principal_point_value
};
std::string ToString(PrincipalPoint p);

// The reason a pose rejected without one is given (the workbench's use box, old session files).
inline constexpr const char* kRejectedByOperator = "rejected by the operator";

struct SessionOptions {
  // nullopt: `given` when the dataset or --intrinsics names an intrinsics file, else joint (which
  // keeps two-focal when the lidar's evidence does not support it: Session::Solve).
  std::optional<IntrinsicsSource> camera_model;
  PrincipalPoint principal_point = PrincipalPoint::kAuto;
  Eigen::Vector2d principal_point_value = Eigen::Vector2d::Zero();
  // The joint refinement's camera: fx = fy, and how many radial terms (k1, k2) it refines.
  bool joint_one_focal = false;
  int joint_radial_terms = 0;
  lidar::LidarDetectionOptions lidar;
  CameraDetectionOptions camera;
  ChessboardPoseOptions chessboard;
  lidar::PlainBoardOptions plain_board;
  extrinsic::CalibrateOptions solver;
  // Every nested options struct's Check: *why names the first value out of range.
  bool Check(std::string* why) const;
};

class Session {
 public:
  // Opens a dataset (see OpenDataset). `intrinsics_file` overrides the dataset's. With the
  // one-focal or two-focal model the intrinsics are estimated from the rings of every pose
  // during Detect (a given file then only lends its principal point, if asked).
  static StatusOr<Session> Open(const std::filesystem::path& dataset,
                                const std::filesystem::path& intrinsics_file,
                                const SessionOptions& options, std::vector<std::string>* warnings);
  // The same from a dataset already read.
  static StatusOr<Session> FromDataset(Dataset dataset,
                                       const std::filesystem::path& intrinsics_file,
                                       const SessionOptions& options);

  const Dataset& dataset() const { return dataset_; }
  // Every file the session reads: the manifest (when there is one), each pose's image and scans,
  // the intrinsics file. What a run writes may be none of them (CheckOutputs).
  std::vector<std::filesystem::path> InputFiles() const;
  // The camera's intrinsics: given, or estimated from the target once every pose is detected.
  const Intrinsics& intrinsics() const { return intrinsics_; }
  // The model asked for (`joint` included, whether or not the last solve could use it).
  IntrinsicsSource camera_model() const { return model_; }
  // Whether the intrinsics are estimated from the rings once every pose is detected (one-focal,
  // two-focal, joint without an intrinsics file).
  bool IntrinsicsEstimated() const {
    return model_ == IntrinsicsSource::kOneFocal || model_ == IntrinsicsSource::kTwoFocal ||
           (model_ == IntrinsicsSource::kJoint && !given_);
  }
  // With an estimated model: the rings-only estimate's details (views used, 1-sigma, why it
  // failed).
  const std::optional<TargetIntrinsicsResult>& intrinsics_estimate() const { return estimate_; }
  // With `joint`, when the last solve refined the intrinsics with the lidar's circles.
  const std::optional<extrinsic::JointResult>& joint_estimate() const { return joint_; }
  // A chessboard target's camera file tested on the accepted poses' corners at the last solve
  // (with camera_model auto); its refit is used when the corners reject the file.
  const std::optional<CornerRefit>& corner_refit() const { return corner_refit_; }
  bool CornersRefitUsed() const { return corner_refit_ && corner_refit_->StartRejected(); }
  // Where the last solve's intrinsics came from: `joint` only when the joint refinement was used,
  // `corners` when a chessboard's corners rejected the file.
  IntrinsicsSource UsedModel() const;
  const SessionOptions& options() const { return options_; }
  const std::vector<PoseState>& poses() const { return poses_; }

  // A chessboard's camera boards fitted again to their corners under k (a result's intrinsics,
  // to draw the boards as the result saw them), k the session's intrinsics from then on; a ring's
  // detections stay.
  void FitBoardsWith(const Intrinsics& k);

  // Operator flags. Reject returns false for an unknown pose id.
  bool Reject(const std::string& id, const std::string& reason = kRejectedByOperator);
  bool Accept(const std::string& id);
  const std::map<std::string, std::string>& rejected() const { return rejected_; }

  // A pose's region of interest in its image (nullopt: the whole image), over the dataset's own;
  // the pose is detected again by the next Detect. False for an unknown pose id.
  bool SetImageRoi(const std::string& id, const std::optional<ImageRoi>& roi);
  // Likewise the pose's box in the lidar frame (nullopt: the dataset's lidar.roi, if any).
  bool SetLidarRoi(const std::string& id, const std::optional<LidarBox>& box);

  // Detects every pose not detected yet (cached; SetOptions with other detection options clears
  // the cache). Returns false when cancelled.
  bool Detect(const std::atomic<bool>* cancel = nullptr, const ProgressFn& progress = {});
  void SetOptions(const SessionOptions& options);
  // Only the options the parameter registry says the solve alone reads (ParameterEffect::kSolve:
  // the solver's, the joint refinement's camera): the detections stay.
  void SetSolveOptions(const SessionOptions& options);

  // Solves from the cached detections (detecting first where needed). The result, also kept as
  // last_result(), lists every pose of the dataset with why it was not used.
  struct SolveOutcome {
    extrinsic::CalibrateSummary summary;
    std::optional<CalibrationResult> result;  // when summary.outcome is kOk
  };
  SolveOutcome Solve(const std::atomic<bool>* cancel = nullptr, const ProgressFn& progress = {});
  const std::optional<CalibrationResult>& last_result() const { return last_result_; }

 private:
  // Changes a pose's entry and has it detected again; false for an unknown id.
  bool EditPose(const std::string& id, const std::function<void(PoseEntry*)>& edit);
  // Estimates the intrinsics from every measured ring and gives each pose its camera pose.
  void EstimateIntrinsics(const ProgressFn& progress);
  // The lidar's spot measured over every detected ring pose, and their circles fitted for it
  // (lidar/lidar_spot.h).
  void FitForSpot();
  std::optional<Eigen::Vector2d> HeldPrincipalPoint() const;
  // The camera intrinsics every pose's circle is taken with, and those circles taken again.
  void UseIntrinsics(const Intrinsics& k);
  // Each usable, accepted pose's pair of features under the current intrinsics.
  std::vector<extrinsic::PosePair> UsablePairs() const;
  // The trust gates on the final solve, its covariance whole (session_gates.cpp): poses that
  // disagree beyond their detections' uncertainty when it matters (InconsistencyMatters), a
  // result whose 1-sigma is above the limit. Each turns the summary into a refusal with its reason.
  bool RefuseInconsistent(extrinsic::CalibrateSummary* summary) const;
  bool RefuseUncertain(extrinsic::CalibrateSummary* summary) const;
  // A kept result's accuracy without ground truth and the next pose to add (session_accuracy.cpp),
  // from the pairs the solve `used`.
  void Assess(const std::vector<extrinsic::PosePair>& used,
              extrinsic::CalibrateSummary* summary) const;
  // With `joint`: the intrinsics refined with the lidar's circles of the poses `out` used, and
  // the transform solved again with them, when the evidence supports it (otherwise `out` stays,
  // and a note says why).
  void RefineWithLidar(SolveOutcome* out, const std::atomic<bool>* cancel,
                       const ProgressFn& progress);
  // What the intrinsics' covariance `k_covariance` (fx, fy, cx, cy) does to the solved transform
  // `T` (6x6, as CalibrateSummary::covariance), through the camera circles of the `used` pairs.
  std::optional<Eigen::Matrix<double, 6, 6>> IntrinsicsCovariance(
      const std::vector<extrinsic::PosePair>& used, const Rigid3& T,
      const Eigen::Matrix4d& k_covariance) const;

  // A chessboard's camera file against the corners of the accepted poses (session_corners.cpp):
  // the intrinsics refitted on them when they reject the file, the file's otherwise, and every
  // pose's camera board fitted again under them. Returns the warning that says so when the refit
  // is used.
  std::string TestFileOnCorners();
  // What the refitted intrinsics' covariance does to the solved transform T, through the camera
  // boards of the `used` pairs (6x6, as CalibrateSummary::covariance).
  std::optional<Eigen::Matrix<double, 6, 6>> CornerIntrinsicsCovariance(
      const std::vector<extrinsic::PosePair>& used, const Rigid3& T) const;

  Dataset dataset_;
  Intrinsics intrinsics_;
  std::optional<Intrinsics> given_;        // the intrinsics file's, when one was named
  std::filesystem::path intrinsics_file_;  // that file
  IntrinsicsSource model_ = IntrinsicsSource::kGiven;
  std::optional<TargetIntrinsicsResult> estimate_;
  std::optional<extrinsic::JointResult> joint_;
  std::optional<CornerRefit> corner_refit_;
  double corner_share_sigma_ = 0;  // m: the refit's share of the last solve's translation 1-sigma
  bool joint_asked_ = false;       // `joint` named by the user, not taken by default
  SessionOptions options_;
  std::vector<PoseState> poses_;
  std::map<std::string, std::string> rejected_;
  std::optional<CalibrationResult> last_result_;
  std::optional<double> hole_shrink_;  // rad, when the ring poses show the lidar's spot
};

// Detects one pose: reads its image and scans and runs both detectors. Without intrinsics
// (estimated later) the camera side stops at the measured ring.
PoseState DetectPose(const Dataset& dataset, const PoseEntry& pose, const Intrinsics* intrinsics,
                     const SessionOptions& options);

}  // namespace ringcal::pipeline
