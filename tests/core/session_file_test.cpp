// Session files: the parameters round trip, old files without them still read, bad values are
// refused with the file and the key named.
#include <gtest/gtest.h>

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
      {R"("principal_point": "value")", "principal_point_value"},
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
  }
}

}  // namespace
}  // namespace ringcal::pipeline
