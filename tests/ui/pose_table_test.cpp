// The pose table's model on its own: what its cells and tooltips say for detections it is given.
#include <gtest/gtest.h>

#include "pose_table_model.h"

namespace ringcal {
namespace {

TEST(PoseTable, TheLidarTooltipAddsWhatTheDetectorSawWhenThePoseIsNotUsable) {
  Dataset dataset;
  for (const std::string id : {"p01", "p02"}) {
    PoseEntry pose;
    pose.id = id;
    pose.image = id + ".png";
    pose.scans = {id + ".pcd"};
    dataset.poses.push_back(pose);
  }
  ui::PoseTableModel model;
  model.SetDataset(dataset);
  std::vector<pipeline::PoseState> poses(2);
  for (size_t i = 0; i < 2; ++i) {
    poses[i].id = dataset.poses[i].id;
    poses[i].detected = true;
    poses[i].lidar.notes = {"a hole candidate at (5.0, 0.1, 0.2) m: radius misfit 4 cm"};
  }
  poses[0].lidar.verdict = "no board with a hole found";
  poses[1].lidar.verdict = "ok";
  model.SetDetections(poses);
  const auto tip = [&](int row) {
    return model.index(row, ui::PoseTableModel::kLidar).data(Qt::ToolTipRole).toString();
  };
  EXPECT_EQ(tip(0),
            "no board with a hole found\n- a hole candidate at (5.0, 0.1, 0.2) m: radius "
            "misfit 4 cm");
  EXPECT_EQ(tip(1), "ok");  // a usable pose keeps its tooltip short
}

}  // namespace
}  // namespace ringcal
