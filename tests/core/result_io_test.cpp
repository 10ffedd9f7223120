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

TEST(ResultIo, RefusesUnknownExtensionAndKeepsExistingFile) {
  test::TempDir dir;
  test::WriteText(dir / "r.txt", "precious");
  EXPECT_FALSE(WriteResult(test::SampleResult(), dir / "r.txt").ok());
  EXPECT_EQ(test::ReadText(dir / "r.txt"), "precious");
}

}  // namespace
}  // namespace ringcal
