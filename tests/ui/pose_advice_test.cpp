// The pose the "what next" line asks for, from the poses a solve used.
#include <gtest/gtest.h>

#include <cmath>

#include "pose_advice.h"

namespace ringcal {
namespace {

pipeline::PoseState Pose(double range, double turn_deg) {
  pipeline::PoseState p;
  p.lidar.usable = true;
  p.lidar.centre = Eigen::Vector3d(range, 0, 0);
  const double a = turn_deg * M_PI / 180;
  p.lidar.normal = Eigen::Vector3d(-std::cos(a), std::sin(a), 0);
  return p;
}

QString Advice(const std::vector<pipeline::PoseState>& poses) {
  std::vector<const pipeline::PoseState*> used;
  for (const pipeline::PoseState& p : poses) used.push_back(&p);
  return ui::PoseToAdd(used);
}

TEST(PoseAdvice, AsksForWhatTheUsedPosesLack) {
  // All facing the lidar within 10 deg: a turned board.
  EXPECT_TRUE(Advice({Pose(3, 0), Pose(5, 5), Pose(7, -5)}).contains("turned"));
  // Turned every way but all about 4 m away: nearer or farther.
  const QString range = Advice({Pose(4, -30), Pose(4.3, 0), Pose(4.5, 30)});
  EXPECT_TRUE(range.contains("nearer or farther")) << range.toStdString();
  EXPECT_TRUE(range.contains("4.0 to 4.5 m")) << range.toStdString();
  // Varied in both: nothing to ask.
  EXPECT_TRUE(Advice({Pose(3, -30), Pose(5, 0), Pose(7, 30)}).isEmpty());
  EXPECT_TRUE(Advice({Pose(3, 0)}).isEmpty());  // one pose says nothing about spread
}

}  // namespace
}  // namespace ringcal
