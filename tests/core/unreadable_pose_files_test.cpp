// A pose's file that is missing or damaged costs that pose's sensor only: an unreadable scan is
// left out of the pose's lidar side, an unreadable image fails its camera side, and the dataset
// still opens and calibrates from the rest.
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

const fs::path kSample = test::DataDir() / "../../resources/sample";

TEST(UnreadablePoseFiles, CostOnlyTheirOwnSensorAndTheRestCalibrates) {
  test::TempDir dir;
  fs::copy(kSample, dir.path(), fs::copy_options::recursive);
  {
    std::ofstream cut(dir / "p03/scan_002.pcd", std::ios::trunc);  // a header, and too few bytes
    cut << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
           "WIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA binary\n\x01\x02";
  }
  fs::remove(dir / "p05/scan_004.pcd");
  fs::remove(dir / "p06/image.png");
  for (const char* s : {"scan_000", "scan_001", "scan_002", "scan_003", "scan_004"})
    fs::remove(dir / "p07" / (std::string(s) + ".pcd"));

  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(dir.path(), {}, {}, &warnings);
  ASSERT_TRUE(session.ok()) << session.message();
  std::string said;
  for (const std::string& w : warnings) said += w + "\n";
  EXPECT_NE(said.find("p05/scan_004.pcd' does not exist"), std::string::npos) << said;
  EXPECT_NE(said.find("p06/image.png' does not exist"), std::string::npos) << said;
  ASSERT_TRUE(session->Detect());
  const auto& poses = session->poses();

  // p03 and p05: their lidar side from the four scans left, the one left out named.
  for (const auto& [row, scan] : {std::pair{2, "scan_002.pcd"}, std::pair{4, "scan_004.pcd"}}) {
    const pipeline::PoseState& p = poses[static_cast<size_t>(row)];
    EXPECT_TRUE(p.Usable()) << p.id << ": " << p.Verdict();
    ASSERT_EQ(p.unread_scans.size(), 1u) << p.id;
    EXPECT_NE(p.unread_scans[0].find(scan), std::string::npos) << p.unread_scans[0];
  }
  // p06: no image, so no camera side; its lidar side is found all the same.
  const pipeline::PoseState& p06 = poses[5];
  EXPECT_FALSE(p06.camera.usable);
  EXPECT_NE(p06.camera.verdict.find("image.png"), std::string::npos) << p06.camera.verdict;
  EXPECT_TRUE(p06.lidar.usable) << p06.lidar.verdict;
  // p07: no scan at all, so no lidar side, and the verdict says none could be read.
  const pipeline::PoseState& p07 = poses[6];
  EXPECT_FALSE(p07.lidar.usable);
  EXPECT_EQ(p07.lidar.code, ReasonCode::kUnreadable) << p07.lidar.verdict;
  EXPECT_TRUE(p07.camera.usable) << p07.camera.verdict;

  const auto outcome = session->Solve();
  ASSERT_TRUE(outcome.result.has_value()) << outcome.summary.message;
  int used = 0;
  for (const PoseOutcome& o : outcome.result->poses) used += o.used;
  EXPECT_EQ(used, 6);  // the eight but p06 and p07
  EXPECT_LT(outcome.result->residual_rms, 0.01);
}

}  // namespace
}  // namespace ringcal
