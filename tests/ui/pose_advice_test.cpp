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

// The hinted board's bearing, turn and tip as the sentence gives them to the degree: a board
// straight ahead is said so, never "0 deg to the left".
TEST(PoseAdvice, TheNextPoseSentenceSaysStraightAheadAndFacingForZeroAngles) {
  extrinsic::NextPoseHint h;
  h.distance = 2.7;
  const QString ahead = ui::NextPoseSentence(h);
  EXPECT_TRUE(ahead.contains("straight ahead")) << ahead.toStdString();
  EXPECT_TRUE(ahead.contains("facing the lidar")) << ahead.toStdString();
  EXPECT_TRUE(ahead.contains("upright")) << ahead.toStdString();
  EXPECT_FALSE(ahead.contains("deg to the")) << ahead.toStdString();
  h.bearing = 0.2 * M_PI / 180;  // reads 0 to the degree
  EXPECT_TRUE(ui::NextPoseSentence(h).contains("straight ahead"));
  h.bearing = 20 * M_PI / 180;
  h.yaw = -30 * M_PI / 180;
  const QString turned = ui::NextPoseSentence(h);
  EXPECT_TRUE(turned.contains("20 deg to the left")) << turned.toStdString();
  EXPECT_TRUE(turned.contains("turned 30 deg to the left")) << turned.toStdString();
}

}  // namespace
}  // namespace ringcal
