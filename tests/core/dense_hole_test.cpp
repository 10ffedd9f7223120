// The pieces of the hole finder for clouds without layers (lidar/dense_hole.h): the centre's
// posterior and the radius bounds from the board points and the beams that went through the hole.
#include <gtest/gtest.h>

#include <cmath>

#include "lidar/dense_border.h"
#include "lidar/hole_posterior.h"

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

}  // namespace
}  // namespace ringcal
