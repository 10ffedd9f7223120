// The known-radius 3D circle fit of the hole (paper III-A, eqs. 7-8): Levenberg-Marquardt in
// Ceres over the centre and the axis angles, a robust loss against stray border points, and the
// board's points holding the circle's plane. The radius is the target's, less what a lidar's spot
// may take off it (kMaxSpotHalfAngle), fitted within those bounds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/verdict.h"
#include "domain/target.h"
#include "lidar/hole_border.h"

namespace ringcal::lidar {

// Board points a circle fit is given for the plane at most (every k-th of them): with 2,000
// points over a 1 m board at 2 cm noise the plane's tilt is known to 0.01 deg, far below what the
// border allows, and a 128-layer lidar gives 6,000 a sweep on a board at 3 m.
constexpr size_t kMaxPlanePointsInFit = 2000;
// m: the smallest sigma a fit is given; a border or a plane that fits better than this is luck.
constexpr double kMinFitSigma = 0.002;

// Every k-th of the board's points, kMaxPlanePointsInFit at most.
std::vector<Eigen::Vector3d> PlanePointsForFit(const std::vector<Eigen::Vector3d>& board);

// The RMS distance of the points to the plane along their beams (where a lidar's noise lies),
// kMinFitSigma at least: the plane sigma of a fit.
double AlongBeamPlaneSigma(const std::vector<Eigen::Vector3d>& points, const PlaneFit& plane);

// rad: the widest half-angle of a lidar's spot the hole fit allows for (the hole looks smaller by
// the spot's radius, lidar/lidar_spot.h). The real recording's VLP-16 showed 2.6 mrad on its
// board's edges (docs/real-data); 3 leaves room without letting two chords fit any radius.
constexpr double kMaxSpotHalfAngle = 0.003;

struct CircleFitOptions {
  double radius = kDefaultRingInnerRadius;  // m, the hole's radius (known)
  double border_sigma = 0.01;               // m, expected scatter of the border points
  double plane_sigma = 0.02;  // m, expected scatter of the board points off their plane
  double robust_scale = 2.5;  // Cauchy loss scale, in sigmas
  // m: how much smaller than `radius` the hole may look (kMaxSpotHalfAngle times the range); the
  // border then fits the apparent radius in [radius - max_spot_shrink, radius]. 0 holds it.
  double max_spot_shrink = 0;
  int max_iterations = 100;  // Ceres' iterations at most: a cap on a fit that does not settle
  // The covariance and the free-radius check: what the last fit of a pose needs, not the fits
  // before it. Without them the covariances stay zero, the free radius is the known one and its
  // sigma infinite (no evidence of a misfit).
  bool uncertainty = true;
  bool Check(std::string* why) const;
};

struct CircleFitResult : Verdict {  // usable: converged; verdict: Ceres' report when not
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();             // toward the lidar
  Eigen::Matrix3d centre_covariance = Eigen::Matrix3d::Zero();  // m^2
  Eigen::Matrix3d normal_covariance = Eigen::Matrix3d::Zero();  // of the unit normal
  double apparent_radius = 0;    // m, the radius the border was fitted with (the spot's shrink off)
  double dark_bias = 0;          // m, how much longer the dark board points read than the bright
  double border_rms = 0;         // m, RMS distance of the border points to the circle
  double free_radius = 0;        // m, the radius when it is fitted too (a check of the target size)
  double free_radius_sigma = 0;  // m, its 1-sigma (large where few layers cross the hole)
  std::vector<double> residuals, weights;  // per border point
  int iterations = 0;
};

// An in-plane basis of the plane with normal n: u horizontal (along a spinning lidar's layers),
// v across them.
void PlaneBasis(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v);

// A starting centre on the plane: across each layer the chord's middle gives the centre's
// position along the layer; the chords' lengths at their heights give the position across. When
// the chords lie close together (dense layers near the hole's top or bottom) their lengths fit a
// centre on either side of them nearly as well; the board's points decide: the true hole holds
// none of them, the mirrored one holds the board beams of the layers beside the chords.
Eigen::Vector3d InitialCentre(const std::vector<BorderPoint>& border, const std::vector<Gap>& gaps,
                              const PlaneFit& plane, double radius,
                              const std::vector<Eigen::Vector3d>& board = {});

// `board` holds the board's bright points, `dark_board` its dark ones (the black ring), which hold
// the plane too but with a range bias of their own, fitted (lidar/dark_returns.h).
CircleFitResult FitKnownRadiusCircle(const std::vector<BorderPoint>& border,
                                     const std::vector<Eigen::Vector3d>& board,
                                     const Eigen::Vector3d& initial_centre,
                                     const Eigen::Vector3d& initial_normal,
                                     const CircleFitOptions& options,
                                     const std::vector<Eigen::Vector3d>& dark_board = {});

}  // namespace ringcal::lidar
