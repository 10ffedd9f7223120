// A lidar's spot, seen in the hole's radius over all the poses. A beam is a cone, not a ray, and
// while any of its spot lies on the board it returns from the board: the hole looks smaller by
// the spot's radius, its half-angle times the range (kMaxSpotHalfAngle, lidar/circle_fit.h). One
// pose's border hardly tells that shrink from where its centre lies (two chords fit a smaller
// hole a little off as well as the right one), but the spot is the lidar's, the same on every
// pose: together the poses' free radii say whether the hole looks smaller, and then every pose's
// circle is fitted with its radius free down to the spot's largest shrink. On the simulator's
// VLP-16 (its spot as the real recording shows it, docs/real-data), 10 sweeps a pose, the
// known-radius centres lie 2.8-3.9 mm off the truth (median of 8 poses, seeds 1-6), 1.4-2.6 mm
// fitted for the spot (tests/core/lidar_spot_test.cpp).
#pragma once

#include <cmath>
#include <vector>

#include "lidar/lidar_detector.h"

namespace ringcal::lidar {

// A shrink this many of its sigmas above none shows a spot: 1 lidar in 740 without one would be
// taken to have one, and its poses then fitted with a radius bounded by the spot's limit.
constexpr double kSpotEvidenceSigmas = 3.0;

struct SpotEvidence {
  int poses = 0;            // poses whose free radius told something (a finite sigma)
  double half_angle = 0;    // rad: how much smaller the hole looks per metre of range
  double sigma = INFINITY;  // rad, its 1-sigma
  bool Shows() const { return poses > 0 && half_angle > kSpotEvidenceSigmas * sigma; }
};

// The inverse-variance weighted mean over the usable poses of (radius - free radius) / range.
SpotEvidence MeasureSpot(const std::vector<const LidarDetection*>& poses, double radius);

// Measures the spot over the poses and fits every usable pose's circle again, its radius free
// down to the spot's limit when the poses show a spot, held at the target's when not (what a pose
// fitted with a spot before more poses came needs).
SpotEvidence FitForLidarSpot(const std::vector<LidarDetection*>& poses, double radius);

}  // namespace ringcal::lidar
