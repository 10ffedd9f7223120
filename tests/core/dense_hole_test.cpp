// The pieces of the hole finder for clouds without layers (lidar/dense_hole.h): the centre's
// posterior and the radius bounds from the board points and the beams that went through the hole.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lidar/dense_border.h"
#include "lidar/hole_posterior.h"
#include "lidar/lidar_detector.h"

namespace ringcal {
namespace {

// A board swept on one side of its hole only leaves the centre free to slide away from that side;
// beams through the hole along that side (a rosette's track, returning from the wall) pin it.
TEST(HolePosterior, BeamsThroughTheHolePinTheCentreTheBoardPointsLeaveFree) {
  const double r = 0.23;
  const Eigen::Vector2d truth(0.01, -0.02);
  std::vector<Eigen::Vector2d> board, through;
  for (int a = -60; a <= 60; a += 2)  // an arc of board points on the +x side, 2 mm out
    board.push_back(
        truth + (r + 0.002) * Eigen::Vector2d(std::cos(a * M_PI / 180), std::sin(a * M_PI / 180)));
  const auto alone = lidar::PosteriorOfCentre(board, {}, Eigen::Vector2d::Zero(), r, 0.06, 0.002);
  // Nothing holds the centre from moving toward -x: the posterior fills the grid that way.
  EXPECT_TRUE(alone.clipped);
  EXPECT_GT(std::sqrt(alone.covariance(0, 0)), 0.01);
  for (double y = -0.1; y <= 0.1; y += 0.007)  // a track just inside the hole's +x edge
    through.push_back(truth + Eigen::Vector2d(std::sqrt(r * r - y * y) - 0.002, y));
  const auto pinned =
      lidar::PosteriorOfCentre(board, through, Eigen::Vector2d::Zero(), r, 0.06, 0.002);
  EXPECT_FALSE(pinned.clipped);
  EXPECT_LT((pinned.mean - truth).norm(), 0.003);
  EXPECT_LT(std::sqrt(pinned.covariance(0, 0)), 0.003);
  EXPECT_GT(std::sqrt(pinned.covariance(0, 0)), 0.0003);  // neither zero
}

// The beams through and the board points bound the radius from both sides, a stray of each
// left out; with too few beams through there is no bound.
TEST(RadiusBounds, LieBetweenTheFarthestBeamThroughAndTheNearestBoardPoint) {
  const Eigen::Vector2d c(0.3, -0.1);
  std::vector<Eigen::Vector2d> board, through;
  for (int a = 0; a < 360; a += 3) {
    const Eigen::Vector2d dir(std::cos(a * M_PI / 180), std::sin(a * M_PI / 180));
    board.push_back(c + (0.232 + 0.0001 * (a % 7)) * dir);
    through.push_back(c + (0.226 - 0.0001 * (a % 5)) * dir);
  }
  board.push_back(c + Eigen::Vector2d(0.1, 0.0));    // a speck in the hole
  through.push_back(c + Eigen::Vector2d(0.0, 0.3));  // a beam through a gap beyond the edge
  const auto bounds = lidar::RadiusBounds(board, through, c);
  ASSERT_TRUE(bounds.has_value());
  EXPECT_NEAR(bounds->first, 0.226, 1e-3);
  EXPECT_NEAR(bounds->second, 0.232, 1e-3);
  EXPECT_FALSE(lidar::RadiusBounds(board, {through[0], through[1]}, c).has_value());
}

// A cloud without layers: random beams over +-10 deg, each returning from the first of a disc
// of radius `occluder` at 3 m (none when 0), a 1 m board at 5 m (with the target's hole when
// `hole`) and a wall at 10 m, all facing the lidar.
Scan RandomBeams(double occluder, bool hole) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-10 * M_PI / 180, 10 * M_PI / 180);
  Scan scan;
  for (int k = 0; k < 60000; ++k) {
    const Eigen::Vector3d dir(1.0, std::tan(angle(rng)), std::tan(angle(rng)));
    double x = 10.0;
    const Eigen::Vector3d at3 = dir * 3.0, at5 = dir * 5.0;
    const double rho5 = at5.tail<2>().norm();
    if (occluder > 0 && at3.tail<2>().norm() < occluder)
      x = 3.0;
    else if (std::abs(at5.y()) < 0.5 && std::abs(at5.z()) < 0.5 && !(hole && rho5 < 0.23))
      x = 5.0;
    const Eigen::Vector3d p = dir * x;
    ScanPoint q;
    q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()),
    q.z = static_cast<float>(p.z());
    scan.points.push_back(q);
  }
  return scan;
}

// A plain board with something round in front of it casts a shadow of the hole's size: no board
// points there, as in a hole, but the beams stopped nearer instead of going through.
TEST(DenseHole, AShadowOfTheHolesSizeIsNotTakenForTheHole) {
  TargetSpec target;  // the ring: a 23 cm hole in a board of 3 outer radii (0.99 m)
  const auto hole = lidar::DetectLidarTarget({RandomBeams(0.0, true)}, target);
  ASSERT_TRUE(hole.usable) << hole.verdict;
  EXPECT_LT((hole.centre - Eigen::Vector3d(5, 0, 0)).norm(), 0.005);
  // An occluder 0.23 x 3 / 5 m across at 3 m: its shadow on the board is the hole's disc.
  const auto shadow = lidar::DetectLidarTarget({RandomBeams(0.23 * 3 / 5, false)}, target);
  EXPECT_FALSE(shadow.usable);
  EXPECT_EQ(shadow.code, ReasonCode::kOccluded) << shadow.verdict;
}

}  // namespace
}  // namespace ringcal
