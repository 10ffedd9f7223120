#include "io/result.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace ringcal {
namespace {

void ExpectSameResult(const CalibrationResult& a, const CalibrationResult& b) {
  EXPECT_LT((a.T_camera_lidar.Matrix() - b.T_camera_lidar.Matrix()).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_TRUE(a.covariance && b.covariance);
  EXPECT_LT((*a.covariance - *b.covariance).cwiseAbs().maxCoeff(), 1e-18);
  ASSERT_TRUE(a.intrinsics && b.intrinsics);
  EXPECT_EQ(a.intrinsics->fx, b.intrinsics->fx);
  EXPECT_EQ(a.intrinsics->cy, b.intrinsics->cy);
  EXPECT_EQ(a.intrinsics->distortion, b.intrinsics->distortion);
  EXPECT_EQ(a.camera_model, b.camera_model);
  ASSERT_TRUE(a.intrinsics_sigma && b.intrinsics_sigma);
  EXPECT_EQ(*a.intrinsics_sigma, *b.intrinsics_sigma);
  ASSERT_EQ(a.distortion_sigma.has_value(), b.distortion_sigma.has_value());
  if (a.distortion_sigma) {
    EXPECT_EQ(*a.distortion_sigma, *b.distortion_sigma);
  }
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].id, b.poses[i].id);
    EXPECT_EQ(a.poses[i].used, b.poses[i].used);
    EXPECT_EQ(a.poses[i].residual_rms, b.poses[i].residual_rms);
    EXPECT_EQ(a.poses[i].reason, b.poses[i].reason);
  }
  EXPECT_EQ(a.residual_rms, b.residual_rms);
  EXPECT_EQ(a.created, b.created);
  EXPECT_EQ(a.software, b.software);
}

class ResultRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(ResultRoundTrip, WriteThenReadGivesTheSameResult) {
  test::TempDir dir;
  const CalibrationResult r = test::SampleResult();
  const auto path = dir / ("result" + GetParam());
  ASSERT_TRUE(WriteResult(r, path).ok());
  auto back = ReadResult(path);
  ASSERT_TRUE(back.ok()) << back.message();
  ExpectSameResult(r, *back);
}

INSTANTIATE_TEST_SUITE_P(JsonAndYaml, ResultRoundTrip, ::testing::Values(".json", ".yaml", ".yml"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param.substr(1);
                         });

TEST(ResultIo, JsonHasTheContractKeys) {
  const auto j = nlohmann::json::parse(ResultToJson(test::SampleResult()));
  for (const char* key :
       {"format", "T_camera_lidar", "translation", "quaternion_xyzw", "covariance",
        "covariance_convention", "intrinsics", "poses", "residual_rms", "created", "software"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["format"], "ringcal-result/1");
  EXPECT_EQ(j["T_camera_lidar"].size(), 4u);
  EXPECT_EQ(j["T_camera_lidar"][3], nlohmann::json::parse("[0,0,0,1]"));
  EXPECT_EQ(j["translation"][1].get<double>(), 0.8);
  EXPECT_EQ(j["intrinsics"]["model"], "two-focal");
  EXPECT_EQ(j["poses"][1]["used"], false);
  EXPECT_EQ(j["poses"][1]["reason"], "mismatched pair: residual 21 cm");
}

TEST(ResultIo, YamlAndJsonHoldTheSameKeys) {
  test::TempDir dir;
  ASSERT_TRUE(WriteResult(test::SampleResult(), dir / "r.yaml").ok());
  ASSERT_TRUE(WriteResult(test::SampleResult(), dir / "r.json").ok());
  const std::string yaml = test::ReadText(dir / "r.yaml");
  const auto j = nlohmann::json::parse(test::ReadText(dir / "r.json"));
  for (auto it = j.begin(); it != j.end(); ++it)
    EXPECT_NE(yaml.find("\n" + it.key() + ":"), std::string::npos) << it.key();
}

TEST(ResultIo, ResultWithoutOptionalPartsRoundTrips) {
  test::TempDir dir;
  CalibrationResult r;
  r.T_camera_lidar = test::SampleResult().T_camera_lidar;
  ASSERT_TRUE(WriteResult(r, dir / "r.json").ok());
  auto back = ReadResult(dir / "r.json");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_FALSE(back->covariance.has_value());
  EXPECT_FALSE(back->intrinsics.has_value());
  EXPECT_FALSE(back->created.empty());
  EXPECT_NE(back->software.find("ringcal"), std::string::npos);
}

TEST(ResultIo, TheAccuracyStatementRoundTripsAndADamagedOneIsRefused) {
  test::TempDir dir;
  CalibrationResult r = test::SampleResult();
  extrinsic::Accuracy a;
  a.predicted_poses = 7;
  a.prediction_rms = 0.0123;
  a.prediction_px_rms = 0.84;
  for (double range : extrinsic::kAccuracyRanges)
    a.ranges.push_back({range, 3.0 / range + 0.5, 0.002 + 1e-4 * range});
  r.accuracy = a;
  for (const char* name : {"r.json", "r.yaml"}) {
    ASSERT_TRUE(WriteResult(r, dir / name).ok());
    auto back = ReadResult(dir / name);
    ASSERT_TRUE(back.ok() && back->accuracy) << name << ": " << back.message();
    EXPECT_EQ(back->accuracy->predicted_poses, 7) << name;
    EXPECT_DOUBLE_EQ(back->accuracy->prediction_px_rms, 0.84) << name;
    ASSERT_EQ(back->accuracy->ranges.size(), 4u) << name;
    EXPECT_DOUBLE_EQ(back->accuracy->ranges[3].range, 50) << name;
    EXPECT_DOUBLE_EQ(back->accuracy->ranges[1].ray_m, 0.003) << name;
  }
  auto j = nlohmann::json::parse(ResultToJson(r));
  j["accuracy"]["at_range"][0]["image_px"] = -1;
  test::WriteText(dir / "bad.json", j.dump());
  auto bad = ReadResult(dir / "bad.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("bad.json"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("image_px"), std::string::npos) << bad.message();
}

TEST(ResultIo, RefusesUnknownExtensionAndKeepsExistingFile) {
  test::TempDir dir;
  test::WriteText(dir / "r.txt", "precious");
  EXPECT_FALSE(WriteResult(test::SampleResult(), dir / "r.txt").ok());
  EXPECT_EQ(test::ReadText(dir / "r.txt"), "precious");
}

}  // namespace
}  // namespace ringcal
