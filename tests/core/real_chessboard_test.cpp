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

  // The recording's camera file does not fit its own corners (F 137 against 3.3 on this
  // machine's build): the intrinsics are refitted on them, and the result says so.
  ASSERT_TRUE(session->corner_refit() && session->corner_refit()->usable);
  EXPECT_GT(session->corner_refit()->statistic, 10 * session->corner_refit()->limit);
  EXPECT_EQ(out.result->camera_model, IntrinsicsSource::kCorners);
  ASSERT_TRUE(out.result->intrinsics_sigma);
  EXPECT_GT((*out.result->intrinsics_sigma)(3), 0.1);  // px: 20 views do not fix cy exactly
  EXPECT_LT((*out.result->intrinsics_sigma)(3), 10.0);
  ASSERT_FALSE(out.summary.warnings.empty());
  EXPECT_EQ(out.summary.warning_codes.front(), ReasonCode::kIntrinsicsFileRefuted)
      << out.summary.warnings.front();

  // Its two halves, each with the intrinsics refitted on its own corners: 11.3 mm / 0.31 deg
  // apart (ringcal_bench_real_chessboard; 17.3 mm / 0.47 deg with the file as given).
  auto half = [&](size_t from, size_t to) {
    for (size_t i = 0; i < session->poses().size(); ++i) {
      session->Accept(session->poses()[i].id);
      if (i < from || i >= to) session->Reject(session->poses()[i].id, "the other half");
    }
    return session->Solve().result;
  };
  const size_t n = session->poses().size();
  const auto first = half(0, n / 2), second = half(n / 2, n);
  ASSERT_TRUE(first && second);
  EXPECT_LT(TranslationDistance(first->T_camera_lidar, second->T_camera_lidar), 0.015);
  EXPECT_LT(RotationDistance(first->T_camera_lidar, second->T_camera_lidar), 0.4 * M_PI / 180);
}

}  // namespace
}  // namespace ringcal
