// The lidar side of a pose (paper III-A): from the pose's scans to the hole's 3D circle, with a
// verdict that says, in words, whether the pose can be used and why not.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/verdict.h"
#include "domain/dataset.h"
#include "domain/scan.h"
#include "lidar/board_finder.h"
#include "lidar/circle_fit.h"
#include "lidar/hole_border.h"

namespace ringcal::lidar {

// The least LidarDetectionOptions::min_layers_on_hole may be: one chord leaves two places for a
// circle of known radius.
constexpr int kFewestLayersOnHole = 2;

struct LidarDetectionOptions {
  LayerOptions layers;
  GapOptions gaps;
  BoardFinderOptions board;
  std::optional<LidarBox> roi;    // lidar frame: only points inside are used
  bool correct_edge_bias = true;  // see BorderPoints()
  // Fewer layers crossing the hole: the pose is not used. Two chords fix a circle of known radius;
  // one leaves two places for it (kFewestLayersOnHole, the least it may be set to).
  int min_layers_on_hole = 2;
  double max_radius_misfit = 0.02;  // m, |fitted free radius - known radius|
  double max_border_rms = 0.03;     // m
  double robust_scale = 2.5;        // Cauchy loss scale of the circle fit, in sigmas
  bool Check(std::string* why) const;
};

struct LidarDetection : Verdict {  // verdict: "ok", or why the pose cannot be used
  // Refused as more than one target is in view: a region of interest around one would choose it
  // (the verdict names the manifest's lidar_roi; the workbench says how to draw one).
  bool needs_region = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // lidar frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, toward the lidar
  Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d normal_covariance = Eigen::Matrix3d::Zero();
  std::vector<BorderPoint> border;            // with residuals and robust weights
  std::vector<Eigen::Vector3d> board_points;  // the target board's points
  PlaneFit board_plane;
  int layers_on_hole = 0;
  int layers = 0;  // layers in the scans
  double border_rms = 0, free_radius = 0;
  double free_radius_sigma = INFINITY;  // m
  double apparent_radius = 0;           // m, the radius the circle was fitted with
  std::vector<std::string> notes;  // what else was seen (rejected candidates, layer clustering)
  // What fitting the circle again takes (RefitLidarCircle): the fit's options, the largest
  // shrink a lidar's spot may give the hole at this range (0: no refit, the dense extractor's),
  // and which board points are dark returns.
  CircleFitOptions circle_fit{};
  std::vector<bool> board_dark;
  bool spot_fitted = false;  // the circle's radius was freed for the lidar's spot
  // Whether a centre and normal were fitted (the ring's circle, a chessboard's board): a fitted
  // normal is a unit vector, an unfitted one zero, so half a unit tells them apart.
  bool HasFit() const { return normal.norm() > kFittedNormalMinNorm; }
  static constexpr double kFittedNormalMinNorm = 0.5;
};

// Merges the pose's scans (their azimuths differ, so the border is sampled finely), finds the
// board with the hole and fits the circle of the target's inner radius.
LidarDetection DetectLidarTarget(const std::vector<Scan>& scans, const TargetSpec& target,
                                 const LidarDetectionOptions& options = {});

// The circle fitted again from the detection's border and board: its radius held at the target's,
// or, with `spot`, free down to the spot's largest shrink (lidar/lidar_spot.h). False, and *d as
// it was, when the detection has nothing to fit again or the fit does not converge.
bool RefitLidarCircle(LidarDetection* d, bool spot);

}  // namespace ringcal::lidar
