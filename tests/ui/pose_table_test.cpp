// The pose table's model on its own: what its cells and tooltips say for detections it is given.
#include <gtest/gtest.h>

#include <QBrush>
#include <QColor>

#include "camera/camera_verdicts.h"
#include "pose_table_model.h"

namespace ringcal {
namespace {

// A dataset of the poses `ids`, and their detections: both sides "ok".
Dataset PosesNamed(const std::vector<std::string>& ids) {
  Dataset dataset;
  for (const std::string& id : ids) {
    PoseEntry pose;
    pose.id = id;
    dataset.poses.push_back(pose);
  }
  return dataset;
}

std::vector<pipeline::PoseState> DetectedOk(const Dataset& dataset) {
  std::vector<pipeline::PoseState> poses(dataset.poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    poses[i].id = dataset.poses[i].id;
    poses[i].detected = true;
    poses[i].camera.Accept();
    poses[i].lidar.Accept();
  }
  return poses;
}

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
  poses[0].lidar.Refuse(ReasonCode::kNoTarget, "no board with a hole found");
  poses[1].lidar.Accept();
  model.SetDetections(poses);
  const auto tip = [&](int row) {
    return model.index(row, ui::PoseTableModel::kLidar).data(Qt::ToolTipRole).toString();
  };
  EXPECT_EQ(tip(0),
            "no board with a hole found\n- a hole candidate at (5.0, 0.1, 0.2) m: radius "
            "misfit 4 cm");
  EXPECT_EQ(tip(1), "ok");  // a usable pose keeps its tooltip short
}

// A detection cancelled before the intrinsics were estimated leaves rings measured whose poses
// wait for them: "waiting", greyed, not a red "failed"; a ring not found is still "failed".
TEST(PoseTable, ARingWaitingForTheIntrinsicsIsNotAFailure) {
  const Dataset dataset = PosesNamed({"p01", "p02"});
  ui::PoseTableModel model;
  model.SetDataset(dataset);
  std::vector<pipeline::PoseState> poses = DetectedOk(dataset);
  poses[0].camera.ring_measured = true;
  poses[0].camera.Refuse(ReasonCode::kWaitsForIntrinsics, kRingWaitsForIntrinsics);
  poses[1].camera.Refuse(ReasonCode::kNoTarget, "no ring found");
  model.SetDetections(poses);
  const auto cell = [&](int row, int role) {
    return model.index(row, ui::PoseTableModel::kCamera).data(role);
  };
  EXPECT_EQ(cell(0, Qt::DisplayRole).toString().toStdString(), "waiting");
  EXPECT_EQ(cell(0, Qt::ToolTipRole).toString().toStdString(), kRingWaitsForIntrinsics);
  EXPECT_EQ(cell(0, Qt::ForegroundRole).value<QBrush>().color(), QColor(120, 120, 120));
  EXPECT_EQ(cell(1, Qt::DisplayRole).toString().toStdString(), "failed");
  EXPECT_EQ(cell(1, Qt::ForegroundRole).value<QBrush>().color(), QColor(190, 30, 30));
}

// Issue 22's basics: a pose the solver left out stands out and says why in its row; a pose the
// operator rejected keeps its last residual, greyed.
TEST(PoseTable, PosesLeftOutStandOutAndRejectedOnesKeepTheirLastResidual) {
  const Dataset dataset = PosesNamed({"p01", "p02", "p03"});
  ui::PoseTableModel model;
  model.SetDataset(dataset);
  model.SetDetections(DetectedOk(dataset));
  CalibrationResult first;
  first.poses = {{"p01", true, 0.0021, "", ReasonCode::kOk, ""},
                 {"p02", false, 1.2,
                  "camera and lidar targets disagree by 120 cm (median pose 0.2 cm): a "
                  "mismatched pair?",
                  ReasonCode::kDisagrees, ""},
                 {"p03", true, 0.0013, "", ReasonCode::kOk, ""}};
  model.SetResult(first);
  const auto cell = [&](int row, int column, int role = Qt::DisplayRole) {
    return model.index(row, column).data(role);
  };
  const QString left_out = cell(1, ui::PoseTableModel::kStatus).toString();
  EXPECT_TRUE(left_out.startsWith("left out: camera and lidar targets disagree"))
      << left_out.toStdString();
  EXPECT_FALSE(left_out.contains("median")) << left_out.toStdString();  // the first clause only
  EXPECT_TRUE(cell(1, ui::PoseTableModel::kStatus, Qt::ToolTipRole).toString().contains("median"));
  EXPECT_TRUE(cell(1, ui::PoseTableModel::kId, Qt::BackgroundRole).isValid());
  EXPECT_FALSE(cell(0, ui::PoseTableModel::kId, Qt::BackgroundRole).isValid());
  EXPECT_EQ(cell(0, ui::PoseTableModel::kStatus).toString().toStdString(), "used");

  // p01 rejected and solved again without it: its 2.1 mm stays, greyed, with a tooltip.
  model.SetRejected("p01", true);
  CalibrationResult second = first;
  second.poses[0] = {"p01", false, 0, "rejected by the operator", ReasonCode::kDisagrees, ""};
  model.SetResult(second);
  EXPECT_EQ(cell(0, ui::PoseTableModel::kStatus).toString().toStdString(), "rejected");
  EXPECT_EQ(cell(0, ui::PoseTableModel::kResidual).toString().toStdString(), "2.1");
  EXPECT_TRUE(cell(0, ui::PoseTableModel::kResidual, Qt::ForegroundRole).isValid());
  EXPECT_TRUE(cell(0, ui::PoseTableModel::kResidual, Qt::ToolTipRole).toString().contains("2.10"));
  EXPECT_FALSE(cell(0, ui::PoseTableModel::kId, Qt::BackgroundRole).isValid());  // not the solver's
  EXPECT_EQ(cell(2, ui::PoseTableModel::kResidual).toString().toStdString(), "1.3");
}

}  // namespace
}  // namespace ringcal
