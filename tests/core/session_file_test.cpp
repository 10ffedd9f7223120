// Session files: the parameters and the summary round trip, old files without them still read,
// bad values are refused with the file and the key named.
#include <gtest/gtest.h>

#include "common/status.h"
#include "pipeline/session_file.h"
#include "test_util.h"

namespace ringcal::pipeline {
namespace {

TEST(SessionFile, ParametersRoundTrip) {
  test::TempDir dir;
  SessionFile f;
  f.dataset = dir / "ds";
  f.rejected["p02"] = "blurred";
  f.options.camera_model = IntrinsicsSource::kOneFocal;
  f.options.principal_point = PrincipalPoint::kValue;
  f.options.principal_point_value = Eigen::Vector2d(321.5, 240.25);
  f.options.camera.min_edge_coverage = 0.55;
  f.options.camera.max_inner_radius_misfit = 0.045;
  f.options.lidar.min_layers_on_hole = 4;
  f.options.lidar.max_border_rms = 0.011;
  f.options.solver.method = extrinsic::Method::kArun;
  f.options.solver.leave_one_out = false;
  f.options.solver.outlier_floor = 0.05;
  ASSERT_TRUE(WriteSessionFile(f, dir / "s.ringcal").ok());
  auto r = ReadSessionFile(dir / "s.ringcal");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->rejected.at("p02"), "blurred");
  EXPECT_EQ(r->options.camera_model, IntrinsicsSource::kOneFocal);
  EXPECT_EQ(r->options.principal_point, PrincipalPoint::kValue);
  EXPECT_EQ(r->options.principal_point_value, Eigen::Vector2d(321.5, 240.25));
  EXPECT_EQ(r->options.camera.min_edge_coverage, 0.55);
  EXPECT_EQ(r->options.camera.max_inner_radius_misfit, 0.045);
  EXPECT_EQ(r->options.lidar.min_layers_on_hole, 4);
  EXPECT_EQ(r->options.lidar.max_border_rms, 0.011);
  EXPECT_EQ(r->options.solver.method, extrinsic::Method::kArun);
  EXPECT_FALSE(r->options.solver.leave_one_out);
  EXPECT_EQ(r->options.solver.outlier_floor, 0.05);
}

TEST(SessionFile, AFileWithoutParametersKeepsTheDefaults) {
  test::TempDir dir;
  test::WriteText(dir / "old.ringcal",
                  R"({"format": "ringcal-session/1", "dataset": "ds", "method": "icp"})");
  auto r = ReadSessionFile(dir / "old.ringcal");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->options.solver.method, extrinsic::Method::kIcp);
  EXPECT_FALSE(r->options.camera_model.has_value());
  EXPECT_EQ(r->options.lidar.min_layers_on_hole, SessionOptions().lidar.min_layers_on_hole);
}

TEST(SessionFile, BadParametersNameTheFileAndTheKey) {
  test::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {R"("min_edge_coverage": 2)", "min_edge_coverage"},
      {R"("camera_model": "three-focal")", "camera_model"},
      {R"("principal_point": "value")", "principal_point_x"},
      {R"("principal_point": "value", "principal_point_value": [3])", "principal_point_value"},
      {R"("min_layers_on_hole": 1)", "min_layers_on_hole"},
      {R"("leave_one_out": "yes")", "leave_one_out"},
  };
  for (const auto& [body, key] : cases) {
    test::WriteText(dir / "bad.ringcal",
                    std::string(R"({"format": "ringcal-session/1", "dataset": "ds", )") +
                        R"("parameters": {)" + body + "}}");
    auto r = ReadSessionFile(dir / "bad.ringcal");
    ASSERT_FALSE(r.ok()) << body;
    EXPECT_NE(r.message().find("bad.ringcal"), std::string::npos) << r.message();
    EXPECT_NE(r.message().find(key), std::string::npos) << r.message();
    EXPECT_EQ(r.code(), StatusCode::kBadValue) << r.message();
  }
}

TEST(SessionFile, TheSummaryRoundTripsAndADamagedOneIsRefused) {
  test::TempDir dir;
  SessionFile f;
  f.dataset = dir / "ds";
  f.result = CalibrationResult{};
  f.result->poses = {{"p01", true, 0.002, "", ReasonCode::kOk, ""},
                     {"p02", false, 3.1, "its residual is 1500 sigma", ReasonCode::kDisagrees, ""}};
  extrinsic::CalibrateSummary s;
  extrinsic::PoseVerdict a, b;
  a.id = "p01";
  a.residual_rms = 0.002;
  a.weight = 0.75;
  a.loo_translation = 0.0042;
  a.loo_rotation = 0.0011;
  a.loo_computed = true;
  a.loo_prediction = extrinsic::Prediction{{0.1, -0.2, 5.004}, {0.1, -0.2, 5.0}};
  b.id = "p02";
  b.used = false;
  b.reason = "its residual is 1500 sigma";
  b.residual_rms = 3.1;
  s.poses = {a, b};
  extrinsic::NextPoseHint hint;
  hint.axis = 2;
  hint.sigma_now = 0.004;
  hint.sigma_after = 0.003;
  hint.centre = {3, 1, 0.1};
  hint.distance = hint.centre.norm();
  hint.bearing = 0.32;
  hint.height = 0.1;
  hint.yaw = -0.26;
  hint.pitch = 0.35;
  s.next_pose = hint;
  s.Warn(ReasonCode::kTooFewPoses, "only 2 poses: the result rests on each of them");
  s.residual_rms = 0.002;
  s.rounds = 3;
  s.hole_shrink = 0.0017;
  f.summary = s;
  ASSERT_TRUE(WriteSessionFile(f, dir / "s.ringcal").ok());
  auto r = ReadSessionFile(dir / "s.ringcal");
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_TRUE(r->summary.has_value());
  const extrinsic::CalibrateSummary& back = *r->summary;
  ASSERT_EQ(back.poses.size(), 2u);
  EXPECT_TRUE(back.poses[0].loo_computed);
  EXPECT_DOUBLE_EQ(back.poses[0].loo_translation, 0.0042);
  EXPECT_DOUBLE_EQ(back.poses[0].loo_rotation, 0.0011);
  EXPECT_DOUBLE_EQ(back.poses[0].weight, 0.75);
  EXPECT_FALSE(back.poses[1].used);
  EXPECT_FALSE(back.poses[1].loo_computed);
  EXPECT_EQ(back.poses[1].reason, "its residual is 1500 sigma");
  EXPECT_EQ(back.warnings, s.warnings);
  EXPECT_EQ(back.warning_codes, s.warning_codes);
  EXPECT_EQ(back.rounds, 3);
  EXPECT_FALSE(back.edge_offset.has_value());
  ASSERT_TRUE(back.hole_shrink.has_value());
  EXPECT_DOUBLE_EQ(*back.hole_shrink, 0.0017);
  ASSERT_TRUE(back.poses[0].loo_prediction.has_value());
  EXPECT_DOUBLE_EQ(back.poses[0].loo_prediction->predicted.z(), 5.004);
  EXPECT_DOUBLE_EQ(back.poses[0].loo_prediction->measured.y(), -0.2);
  EXPECT_FALSE(back.poses[1].loo_prediction.has_value());
  ASSERT_TRUE(back.next_pose.has_value());
  EXPECT_EQ(back.next_pose->axis, 2);
  EXPECT_DOUBLE_EQ(back.next_pose->sigma_after, 0.003);
  EXPECT_DOUBLE_EQ(back.next_pose->centre.y(), 1);
  EXPECT_DOUBLE_EQ(back.next_pose->yaw, -0.26);
  EXPECT_DOUBLE_EQ(back.next_pose->pitch, 0.35);

  const std::pair<const char*, const char*> cases[] = {
      {R"({"poses": [{"id": "p01", "loo_translation": "far"}]})", "loo_translation"},
      {R"({"poses": [{"id": "p01", "residual_rms": 1e300}]})", "residual_rms"},
      {R"({"poses": [{"used": true}]})", "'id'"},
      {R"({"warnings": [3]})", "warnings"},
      {R"({"hole_shrink": null})", "hole_shrink"},
      {R"({"poses": [{"id": "p01", "loo_predicted": [1, 2], "measured": [1, 2, 3]}]})",
       "loo_predicted"},
      {R"({"next_pose": {"axis": 7}})", "axis"},
      {R"({"next_pose": {"centre": "here"}})", "centre"},
  };
  for (const auto& [body, key] : cases) {
    test::WriteText(dir / "bad.ringcal",
                    std::string(R"({"format": "ringcal-session/1", "dataset": "ds", "result": )") +
                        ResultToJson(*f.result) + R"(, "summary": )" + body + "}");
    auto bad = ReadSessionFile(dir / "bad.ringcal");
    ASSERT_FALSE(bad.ok()) << body;
    EXPECT_NE(bad.message().find("bad.ringcal"), std::string::npos) << bad.message();
    EXPECT_NE(bad.message().find(key), std::string::npos) << bad.message();
    EXPECT_EQ(bad.code(), StatusCode::kBadValue) << bad.message();
  }
}

Dataset TwoPoses() {
  Dataset d;
  d.poses.push_back({"p1", "p1.png", {"p1.pcd"}, ImageRoi{1, 2, 30, 40}, std::nullopt});
  d.poses.push_back({"p2", "p2.png", {"p2.pcd"}, std::nullopt, LidarBox{{0, 0, 0}, {1, 1, 1}}});
  return d;
}

// What `OpenSessionFile` and the workbench's opening of a session share: each region on its
// pose (a cleared one clears the dataset's), each rejection on its pose, and a pose the dataset
// no longer has one warning naming it, the rest applied.
TEST(SessionFile, RegionsAndRejectionsGoOnTheirPosesAndAPoseGoneIsAWarning) {
  Dataset d = TwoPoses();
  std::vector<std::string> warnings;
  PutSessionRegions({{"p1", std::nullopt}, {"p2", ImageRoi{5, 6, 70, 80}}, {"gone", std::nullopt}},
                    {{"p2", std::nullopt}}, &d, &warnings);
  EXPECT_FALSE(d.poses[0].image_roi.has_value());
  EXPECT_EQ(d.poses[1].image_roi, (ImageRoi{5, 6, 70, 80}));
  EXPECT_FALSE(d.poses[1].lidar_roi.has_value());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'gone'"), std::string::npos) << warnings[0];

  auto session = Session::FromDataset(d, {}, {});
  ASSERT_TRUE(session.ok()) << session.message();
  warnings.clear();
  RejectAsSaved({{"p2", "blurred"}, {"p9", "gone too"}}, &*session, &warnings);
  EXPECT_EQ(session->rejected(), (std::map<std::string, std::string>{{"p2", "blurred"}}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'p9'"), std::string::npos) << warnings[0];
}

// A file from before the summary was kept: its verdicts rebuilt from the result's poses, the
// transform and covariance the result's; a kept summary is taken as it is; no result, none.
TEST(SessionFile, TheSummaryIsTheSavedOneOrRebuiltFromTheResult) {
  SessionFile f;
  EXPECT_FALSE(SavedSummary(f).has_value());
  CalibrationResult r;
  r.T_camera_lidar = Rigid3(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, -0.2, 0.3));
  r.residual_rms = 0.004;
  r.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-6;
  PoseOutcome used, refused;
  used.id = "p1", used.used = true, used.residual_rms = 0.003;
  refused.id = "p2", refused.used = false, refused.reason = "rejected by the operator";
  r.poses = {used, refused};
  f.result = r;
  auto s = SavedSummary(f);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->outcome, extrinsic::CalibrateSummary::Outcome::kOk);
  ASSERT_EQ(s->poses.size(), 2u);
  EXPECT_EQ(s->poses[0].id, "p1");
  EXPECT_TRUE(s->poses[0].used);
  EXPECT_EQ(s->poses[0].residual_rms, 0.003);
  EXPECT_FALSE(s->poses[1].used);
  EXPECT_EQ(s->poses[1].reason, "rejected by the operator");
  EXPECT_EQ(s->residual_rms, 0.004);
  EXPECT_EQ(s->T_camera_lidar.translation(), Eigen::Vector3d(0.1, -0.2, 0.3));
  ASSERT_TRUE(s->covariance.has_value());
  EXPECT_EQ((*s->covariance)(2, 2), 1e-6);

  extrinsic::CalibrateSummary kept;
  kept.Warn(ReasonCode::kTooFewPoses, "only 3 poses");
  kept.residual_rms = 0.005;
  f.summary = kept;
  s = SavedSummary(f);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->warnings, kept.warnings);
  EXPECT_EQ(s->residual_rms, 0.005);
  EXPECT_TRUE(s->poses.empty());
  EXPECT_EQ(s->T_camera_lidar.translation(), Eigen::Vector3d(0.1, -0.2, 0.3));
}

}  // namespace
}  // namespace ringcal::pipeline
