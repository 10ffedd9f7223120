// The calibration's outcome: the transform with its covariance, the intrinsics it was computed
// under, each pose's use, the accuracy and the parameters. Its file (format ringcal-result/1) is
// io/result.h's.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "camera/intrinsics.h"
#include "common/reason.h"
#include "extrinsic/accuracy.h"
#include "geometry/rigid3.h"

namespace ringcal {

inline constexpr const char* kCovarianceConvention =
    "6x6 over [rotation vector (rad) of a right perturbation R*exp([w]x), translation (m)], "
    "order wx wy wz tx ty tz";

struct PoseOutcome {
  std::string id;
  bool used = true;
  double residual_rms = 0;  // m
  std::string reason;       // why not used (empty when used)
  // The same as a code, and which side gave it ("camera", "lidar"; empty for the solve's own, the
  // operator's or a file's); kOk when used.
  ReasonCode code = ReasonCode::kOk;
  std::string side;
  // Not used, for this reason: the code and the words set together.
  void Refuse(ReasonCode why_code, std::string why, std::string by = "") {
    used = false;
    code = why_code;
    reason = std::move(why);
    side = std::move(by);
  }
};

// A value a result was computed with (pipeline/parameters.h says what each key is): a number,
// a switch or a choice.
using ParameterValue = std::variant<double, bool, std::string>;
struct ParameterSetting {
  std::string key;
  ParameterValue value;
};

struct CalibrationResult {
  Rigid3 T_camera_lidar;
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;  // absent = not estimated
  std::optional<Intrinsics> intrinsics;
  IntrinsicsSource camera_model = IntrinsicsSource::kGiven;
  // With intrinsics estimated (camera_model not given): the 1-sigma of fx, fy, cx, cy in pixels,
  // 0 for a value held.
  std::optional<Eigen::Vector4d> intrinsics_sigma;
  // With the radial distortion estimated too (the joint refinement's k1, k2): their 1-sigma, 0
  // for a term held.
  std::optional<Eigen::Vector2d> distortion_sigma;
  std::vector<PoseOutcome> poses;
  double residual_rms = 0;  // m
  // Leave-one-out prediction error and the 1-sigma at ranges (extrinsic/accuracy.h).
  std::optional<extrinsic::Accuracy> accuracy;
  // The parameters it was computed with, so that what is drawn from it (`ringcal overlay`) is
  // detected as it was; empty in files written before they were kept.
  std::vector<ParameterSetting> parameters;
  std::string created;   // ISO 8601; filled in when written if empty
  std::string software;  // "ringcal VERSION"; filled in when written if empty
};

}  // namespace ringcal
