#include "lidar/hole_verdicts.h"

#include <cmath>
#include <sstream>

namespace ringcal::lidar {

namespace {

// The free radius is a misfit when it is off by more than the user's tolerance and by more than
// this many of its own sigmas (two layers near the hole's top hardly tell the radius).
constexpr double kRadiusSigmas = 3.0;
// A ring board's side, in outer radii, when the manifest gives no board size: the paper's board
// (a 0.33 m ring on a board about 1 m wide).
constexpr double kDefaultBoardSideInOuterRadii = 3.0;

}  // namespace

double BoardHalfDiagonal(const TargetSpec& target) {
  const double side = kDefaultBoardSideInOuterRadii * target.outer_radius;
  return 0.5 * std::hypot(target.board_width.value_or(side), target.board_height.value_or(side));
}

std::string Centimetres(double m) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << m * 100 << " cm";
  return s.str();
}

Verdict CircleVerdict(const CircleFitResult& fit, const TargetSpec& target,
                      const LidarDetectionOptions& o, double scatter_limit) {
  Verdict v;
  const double misfit = std::abs(fit.free_radius - target.inner_radius);
  if (misfit > std::max(o.max_radius_misfit, kRadiusSigmas * fit.free_radius_sigma))
    v.Refuse(ReasonCode::kSizeMisfit, "radius misfit " + Centimetres(misfit) +
                                          " (the border fits a hole of radius " +
                                          Centimetres(fit.free_radius) + "): wrong target size?");
  else if (!fit.usable)
    v.Refuse(ReasonCode::kNotConverged, "the circle fit did not converge: " + fit.verdict);
  else if (fit.border_rms > scatter_limit)
    v.Refuse(ReasonCode::kPoorFit, "the border points scatter by " + Centimetres(fit.border_rms) +
                                       " about the circle: a partly hidden hole or stray points");
  else
    v.Accept();
  return v;
}

void RefuseASecondHole(const std::vector<Eigen::Vector3d>& usable, const TargetSpec& target,
                       LidarDetection* best) {
  std::vector<Eigen::Vector3d> others;
  for (const Eigen::Vector3d& c : usable)
    if ((c - best->centre).norm() > 2 * target.outer_radius) others.push_back(c);
  if (!best->usable || others.empty()) return;
  best->needs_region = true;
  best->code = ReasonCode::kSeveralTargets;
  best->usable = false;
  best->verdict = std::to_string(others.size() + 1) + " boards with a hole of the target's " +
                  "radius in view (at " + FormatPoint(best->centre);
  for (const Eigen::Vector3d& c : others) best->verdict += " and " + FormatPoint(c);
  best->verdict +=
      "): give a lidar region of interest around the target (lidar_roi in dataset.yaml)";
}

}  // namespace ringcal::lidar
