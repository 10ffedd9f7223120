// The chessboard target on the real ACFR recording (tests/data/acfr-vlp16: its manifest;
// the data in the workplace's shared real-data folder, RINGCAL_REAL_DATA). Skipped where the
// recording is not on the machine.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

fs::path Recording() {
  const char* env = std::getenv("RINGCAL_REAL_DATA");
  return fs::path(env ? env : RINGCAL_REAL_DATA) / "acfr-vlp16";
}

TEST(RealChessboard, CalibratesTheAcfrRecordingWithEveryPoseAccountedFor) {
  const fs::path data = Recording();
  if (!fs::exists(data / "pcd")) GTEST_SKIP() << "no real recording at " << data;
  test::TempDir dir;
  fs::copy(test::DataDir() / "acfr-vlp16" / "dataset.yaml", dir / "dataset.yaml");
  fs::copy(test::DataDir() / "acfr-vlp16" / "camera_info.yaml", dir / "camera_info.yaml");
  fs::copy(data / "images", dir / "images");
  fs::copy(data / "pcd", dir / "pcd");
  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(dir.path(), {}, {}, &warnings);
  ASSERT_TRUE(session.ok()) << session.message();
  const auto out = session->Solve();
  ASSERT_TRUE(out.result.has_value()) << out.summary.message;
  int used = 0;
  const Rigid3 T_lidar_camera = out.result->T_camera_lidar.Inverse();
  for (size_t i = 0; i < session->poses().size(); ++i) {
    const pipeline::PoseState& p = session->poses()[i];
    const PoseOutcome& o = out.result->poses[i];
    EXPECT_TRUE(o.used || !o.reason.empty()) << p.id;
    if (!o.used) continue;
    ++used;
    // The lidar's board is where the camera's board lands in the lidar frame.
    EXPECT_LT((T_lidar_camera * p.camera.centre - p.lidar.centre).norm(), 0.05) << p.id;
  }
  EXPECT_GE(used, 16);
  EXPECT_LT(out.result->residual_rms, 0.03);
}

}  // namespace
}  // namespace ringcal
