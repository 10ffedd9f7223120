#include "pipeline/summary_text.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>
#include <vector>

#include "geometry/rotation.h"

namespace ringcal::pipeline {

namespace {

void Append(std::string* out, const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  *out += buf;
}

constexpr double kToDeg = 180 / M_PI;

// m: the ranges at which the summary restates the lidar's spot as a length: a chessboard's (the
// recording's boards stand 1.5 to 4 m off) and a ring target's (the paper's, 3 to 8 m).
constexpr double kNearBoardRangeM = 2;
constexpr double kRingRangeM = 5;

// How the hinted board is turned about the vertical and tipped about its horizontal axis.
std::string Turn(const extrinsic::NextPoseHint& h) {
  if (h.FacesTheLidar()) return "facing the lidar";
  std::string out;
  Append(&out, "its face turned %.0f deg to the %s", std::abs(h.yaw) * kToDeg,
         h.yaw > 0 ? "right" : "left");
  return out;
}

// Where the hinted board stands seen from the lidar: "straight ahead", "20 deg left".
std::string Bearing(const extrinsic::NextPoseHint& h) {
  if (h.Ahead()) return "straight ahead";
  std::string out;
  Append(&out, "%.0f deg %s", std::abs(h.bearing) * kToDeg, h.bearing >= 0 ? "left" : "right");
  return out;
}

std::string Tip(const extrinsic::NextPoseHint& h) {
  if (h.Upright()) return "upright";
  std::string out;
  Append(&out, "tipped %.0f deg %s", std::abs(h.pitch) * kToDeg, h.pitch > 0 ? "back" : "forward");
  return out;
}

// How accurate the result is where it is used, and the pose to add next: short lines, as narrow
// as the others (the workbench's dock).
void AppendAccuracy(std::string* out, const extrinsic::CalibrateSummary& s,
                    const CalibrationResult& r) {
  if (r.accuracy && r.accuracy->predicted_poses > 0) {
    const extrinsic::Accuracy& a = *r.accuracy;
    Append(out, "prediction (leave-one-out, %d poses):\n  %.1f mm", a.predicted_poses,
           1000 * a.prediction_rms);
    if (a.prediction_px_rms > 0) Append(out, ", %.2f px", a.prediction_px_rms);
    *out += " RMS\n";
  }
  if (r.accuracy && !r.accuracy->ranges.empty()) {
    std::string head = "1-sigma at", image = "  image [px]:", ray = "  ray [cm]:  ";
    for (const extrinsic::RangeAccuracy& m : r.accuracy->ranges) {
      Append(&head, " %5.0f m", m.range);
      Append(&image, " %7.2f", m.image_px);
      Append(&ray, " %7.2f", 100 * m.ray_m);
    }
    *out += head + "\n" + image + "\n" + ray + "\n";
  }
  if (s.next_pose) {
    const extrinsic::NextPoseHint& h = *s.next_pose;
    Append(out, "next pose: %s worst, %.2f mm;\n", extrinsic::AxisName(h.axis), 1000 * h.sigma_now);
    Append(out, "  board at %.1f m, %s, %.2f m %s,\n", h.distance, Bearing(h).c_str(),
           std::abs(h.height), h.height >= 0 ? "up" : "down");
    Append(out, "  %s, %s:\n", Turn(h).c_str(), Tip(h).c_str());
    Append(out, "  %.2f mm expected\n", 1000 * h.sigma_after);
  }
}

}  // namespace

std::string SolvedLine(const extrinsic::CalibrateSummary& s) {
  std::string left_out;
  size_t used = 0;
  for (const extrinsic::PoseVerdict& v : s.poses) {
    if (v.used) {
      ++used;
      continue;
    }
    left_out += (left_out.empty() ? "" : ", ") + v.id;
  }
  std::string out;
  Append(&out, "solved from %zu of %zu poses", used, s.poses.size());
  if (!left_out.empty()) out += " (" + left_out + " left out)";
  Append(&out, ": residual %.2f mm", 1000 * s.residual_rms);
  return out;
}

std::string FormatSummary(const extrinsic::CalibrateSummary& s, const CalibrationResult& r,
                          bool warnings, size_t verdict_chars) {
  std::string out;
  const Rigid3& T = r.T_camera_lidar;
  const Eigen::Matrix4d m = T.Matrix();
  Append(&out, "T_camera_lidar (p_camera = R * p_lidar + t):\n");
  for (int i = 0; i < 4; ++i)
    Append(&out, "  [% .6f % .6f % .6f % .6f]\n", m(i, 0), m(i, 1), m(i, 2), m(i, 3));
  const Eigen::Vector3d rpy = RollPitchYawFromMatrix(T.RotationMatrix()) * 180 / M_PI;
  const Eigen::Quaterniond& q = T.rotation();
  Append(&out, "translation [m]:        % .4f % .4f % .4f\n", T.translation().x(),
         T.translation().y(), T.translation().z());
  Append(&out, "roll pitch yaw [deg]:   % .4f % .4f % .4f\n", rpy.x(), rpy.y(), rpy.z());
  // Not padded to the column of the lines above: with four values it would be the one line the
  // workbench's results dock cuts at its default width.
  Append(&out, "quaternion xyzw: % .6f % .6f % .6f % .6f\n", q.x(), q.y(), q.z(), q.w());
  if (r.covariance) {
    const auto& c = *r.covariance;
    // Two lines, as narrow as the others: the workbench shows this text in a dock.
    Append(&out, "1-sigma rotation [deg]:  %.4f  %.4f  %.4f\n", std::sqrt(c(0, 0)) * 180 / M_PI,
           std::sqrt(c(1, 1)) * 180 / M_PI, std::sqrt(c(2, 2)) * 180 / M_PI);
    Append(&out, "1-sigma transl. [mm]:    %.2f  %.2f  %.2f\n", 1000 * std::sqrt(c(3, 3)),
           1000 * std::sqrt(c(4, 4)), 1000 * std::sqrt(c(5, 5)));
  }
  if (r.intrinsics && r.intrinsics_sigma && r.camera_model != IntrinsicsSource::kGiven) {
    // Estimated intrinsics: two values a line, as narrow as the lines above.
    const Intrinsics& k = *r.intrinsics;
    const Eigen::Vector4d& sg = *r.intrinsics_sigma;
    auto value = [&](const char* name, double v, double sigma, int decimals = 2) {
      char buf[64];
      if (sigma > 0)
        std::snprintf(buf, sizeof buf, "%s %.*f +- %.*f", name, decimals, v, decimals, sigma);
      else
        std::snprintf(buf, sizeof buf, "%s %.*f (held)", name, decimals, v);
      return std::string(buf);
    };
    Append(&out, "intrinsics [px] (%s):\n", ToString(r.camera_model).c_str());
    if (r.camera_model == IntrinsicsSource::kOneFocal)
      Append(&out, "  %s  fy = fx\n", value("fx", k.fx, sg(0)).c_str());
    else
      Append(&out, "  %s  %s\n", value("fx", k.fx, sg(0)).c_str(),
             value("fy", k.fy, sg(1)).c_str());
    Append(&out, "  %s  %s\n", value("cx", k.cx, sg(2)).c_str(), value("cy", k.cy, sg(3)).c_str());
    if (r.distortion_sigma && k.distortion.size() >= 2) {
      const Eigen::Vector2d& d = *r.distortion_sigma;
      Append(&out, "  %s  %s\n", value("k1", k.distortion[0], d(0), 4).c_str(),
             value("k2", k.distortion[1], d(1), 4).c_str());
    }
  }
  Append(&out, "residual RMS: %.2f mm over the used poses\n", 1000 * r.residual_rms);
  // The lidar sees a board larger by its beam's spot: as an angle, and at a board's range.
  if (s.edge_offset)
    Append(&out, "edges: lidar %.2f mrad out, %.1f mm at %.0f m\n", 1000 * *s.edge_offset,
           1000 * kNearBoardRangeM * *s.edge_offset, kNearBoardRangeM);
  // The hole looks smaller by the same spot (lidar/lidar_spot.h).
  if (s.hole_shrink)
    Append(&out, "hole: lidar %.2f mrad in, %.1f mm at %.0f m\n", 1000 * *s.hole_shrink,
           1000 * kRingRangeM * *s.hole_shrink, kRingRangeM);
  AppendAccuracy(&out, s, r);
  out += "\n";
  Append(&out, "%-8s %-5s %9s %9s %9s  %s\n", "pose", "used", "rms[mm]", "loo[mm]", "loo[deg]",
         "verdict");
  // "-" where there is no number: a pose the solve never saw (not usable, or rejected by the
  // user) has no residual, and no pose has a leave-one-out shift when it was not computed.
  auto number = [](bool known, const char* fmt, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, fmt, v);
    return known ? std::string(buf) : std::string("-");
  };
  // Cut by characters of UTF-8 text, not bytes: a reason may hold non-ASCII (an id, a path).
  auto verdict = [verdict_chars](const std::string& reason) {
    std::vector<size_t> starts;  // where each character begins
    for (size_t i = 0; i < reason.size(); ++i)
      if ((static_cast<unsigned char>(reason[i]) & 0xC0) != 0x80) starts.push_back(i);
    if (verdict_chars == 0 || starts.size() <= verdict_chars) return reason;
    return reason.substr(0, starts[verdict_chars - 1]) + "\u2026";
  };
  for (const PoseOutcome& p : r.poses) {
    const extrinsic::PoseVerdict* v = nullptr;
    for (const auto& candidate : s.poses)
      if (candidate.id == p.id) v = &candidate;
    const bool loo = v && v->loo_computed;
    Append(&out, "%-8s %-5s %9s %9s %9s  %s\n", p.id.c_str(), p.used ? "yes" : "no",
           number(v != nullptr, "%.2f", 1000 * p.residual_rms).c_str(),
           number(loo, "%.2f", loo ? 1000 * v->loo_translation : 0).c_str(),
           number(loo, "%.3f", loo ? v->loo_rotation * 180 / M_PI : 0).c_str(),
           p.used ? "ok" : verdict(p.reason).c_str());
  }
  if (warnings)
    for (const std::string& w : s.warnings) Append(&out, "warning: %s\n", w.c_str());
  return out;
}

std::string DescribeNextPose(const extrinsic::NextPoseHint& h) {
  std::string out;
  Append(&out, "a board at %.1f m, %s, %.2f m %s, %s, %s (%s 1-sigma %.2f -> %.2f mm)", h.distance,
         Bearing(h).c_str(), std::abs(h.height), h.height >= 0 ? "up" : "down", Turn(h).c_str(),
         Tip(h).c_str(), extrinsic::AxisName(h.axis), 1000 * h.sigma_now, 1000 * h.sigma_after);
  return out;
}

std::string FormatIntrinsicsEstimate(IntrinsicsSource model, const TargetIntrinsicsResult& e) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  if (!e.usable) {
    s << "camera intrinsics (" << ToString(model) << "): not estimated: " << e.verdict << "\n";
    return s.str();
  }
  const Intrinsics& k = e.intrinsics;
  auto value = [&](const char* name, double v, double sigma) {
    s << "  " << name << " " << v;
    if (sigma > 0)
      s << " +- " << sigma;
    else
      s << " (held)";
    s << "\n";
  };
  // With `joint` this is its start: the two-focal estimate from the rings alone.
  s << "camera intrinsics estimated from the target ("
    << (model == IntrinsicsSource::kJoint ? std::string("two-focal, the rings alone")
                                          : ToString(model))
    << ", " << e.views_used.size() << " views, edge RMS " << e.rms_px << " px):\n";
  value("fx", k.fx, e.sigma(0));
  if (model == IntrinsicsSource::kOneFocal)
    s << "  fy = fx (one-focal)\n";
  else
    value("fy", k.fy, e.sigma(1));
  value("cx", k.cx, e.sigma(2));
  value("cy", k.cy, e.sigma(3));
  for (const std::string& w : e.warnings) s << "  note: " << w << "\n";
  return s.str();
}

}  // namespace ringcal::pipeline
