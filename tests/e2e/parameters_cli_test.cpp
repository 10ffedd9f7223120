// The parameters on the command line: `--set`, `--help-parameters`, a workbench session run by
// `ringcal calibrate`, and `overlay` detecting with the result's own parameters.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "io/result.h"
#include "pipeline/parameters.h"
#include "pipeline/session_file.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

fs::path Sample() {
  return test::DataDir() / "../../resources/sample";
}

const ParameterValue* Setting(const CalibrationResult& r, const std::string& key) {
  for (const ParameterSetting& s : r.parameters)
    if (s.key == key) return &s.value;
  return nullptr;
}

const PoseOutcome* Pose(const CalibrationResult& r, const std::string& id) {
  for (const PoseOutcome& p : r.poses)
    if (p.id == id) return &p;
  return nullptr;
}

TEST(ParametersCli, ASessionFileRunsWithItsRejectionsRegionsAndParameters) {
  test::TempDir dir;
  fs::copy(Sample(), dir / "ds", fs::copy_options::recursive);
  pipeline::SessionFile session;
  session.dataset = dir / "ds";
  session.rejected["p03"] = "blurred, says the operator";
  session.image_rois["p05"] = ImageRoi{0, 0, 40, 40};  // nowhere near its ring
  session.options.solver.outlier_floor = 0.05;
  session.options.solver.leave_one_out = false;
  ASSERT_TRUE(pipeline::WriteSessionFile(session, dir / "rig.ringcal").ok());

  const auto result = dir / "r.json";
  test::CliRun c =
      test::Ringcal("calibrate " + (dir / "rig.ringcal").string() + " -o " + result.string(), dir);
  ASSERT_EQ(c.code, 0) << c.err;
  auto r = ReadResult(result);
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_TRUE(Pose(*r, "p03") && Pose(*r, "p05") && Pose(*r, "p01"));
  EXPECT_FALSE(Pose(*r, "p03")->used);
  EXPECT_EQ(Pose(*r, "p03")->reason, "blurred, says the operator");
  EXPECT_FALSE(Pose(*r, "p05")->used);  // its ring is outside the region the session drew
  EXPECT_TRUE(Pose(*r, "p01")->used);
  ASSERT_TRUE(Setting(*r, "outlier_floor") && Setting(*r, "leave_one_out"));
  EXPECT_EQ(std::get<double>(*Setting(*r, "outlier_floor")), 0.05);
  EXPECT_EQ(std::get<bool>(*Setting(*r, "leave_one_out")), false);

  // --set and the named options change only what they name; the session's other values stay.
  c = test::Ringcal("calibrate " + (dir / "rig.ringcal").string() + " -o " + result.string() +
                        " --set outlier_floor=0.03 --method arun",
                    dir);
  ASSERT_EQ(c.code, 0) << c.err;
  r = ReadResult(result);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(std::get<double>(*Setting(*r, "outlier_floor")), 0.03);
  EXPECT_EQ(std::get<std::string>(*Setting(*r, "method")), "arun");
  EXPECT_EQ(std::get<bool>(*Setting(*r, "leave_one_out")), false);
  EXPECT_FALSE(Pose(*r, "p03")->used);
}

// detect takes --set too: a detection parameter changes what it finds.
TEST(ParametersCli, DetectTakesTheParametersOfTheCommandLine) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "d.json").string();
  const test::CliRun plain = test::Ringcal("detect " + Sample().string() + out, dir);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(plain.out.find("8 of 8 poses usable"), std::string::npos) << plain.out;
  const test::CliRun strict =
      test::Ringcal("detect " + Sample().string() + out + " --set min_layers_on_hole=1000", dir);
  ASSERT_EQ(strict.code, 0) << strict.err;
  EXPECT_NE(strict.out.find("0 of 8 poses usable"), std::string::npos) << strict.out;
}

TEST(ParametersCli, HelpListsEveryParameterAndABadSetNamesItsKey) {
  test::TempDir dir;
  const test::CliRun help = test::Ringcal("calibrate --help-parameters", dir);
  ASSERT_EQ(help.code, 0) << help.err;
  const pipeline::SessionOptions defaults;
  for (const pipeline::Parameter& p : pipeline::Parameters()) {
    const size_t at = help.out.find("\n  " + p.key + "  [");
    ASSERT_NE(at, std::string::npos) << p.key;
    EXPECT_NE(help.out.find("default " + p.Format(p.Get(defaults)), at), std::string::npos)
        << p.key;
  }

  for (const char* bad : {"max_border_rms=2", "max_border_rms=abc", "min_layers_on_hole=1",
                          "method=fast", "leave_one_out=maybe", "nothing=1", "=3"}) {
    const test::CliRun c = test::Ringcal(
        "calibrate " + Sample().string() + " -o " + (dir / "r.json").string() + " --set " + bad,
        dir);
    EXPECT_EQ(c.code, 2) << bad;
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    EXPECT_NE(c.err.find("'" + (key.empty() ? std::string(bad) : key) + "'"), std::string::npos)
        << c.err;
    EXPECT_FALSE(fs::exists(dir / "r.json")) << bad;
  }
  // A named option goes through the same ranges.
  const test::CliRun pp =
      test::Ringcal("calibrate " + Sample().string() + " -o " + (dir / "r.json").string() +
                        " --camera-model two-focal --principal-point=-5,3",
                    dir);
  EXPECT_EQ(pp.code, 2);
  EXPECT_NE(pp.err.find("'principal_point_x'"), std::string::npos) << pp.err;
  EXPECT_FALSE(fs::exists(dir / "r.json"));
}

TEST(ParametersCli, OverlayRefusesAResultWhoseParametersAreDamaged) {
  test::TempDir dir;
  CalibrationResult r = test::SampleResult();
  r.parameters = {{"min_layers_on_hole", -4.0}};
  ASSERT_TRUE(WriteResult(r, dir / "r.json").ok());
  const test::CliRun c =
      test::Ringcal("overlay " + Sample().string() + " " + (dir / "r.json").string() + " -o " +
                        (dir / "pictures").string(),
                    dir);
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("r.json"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("'min_layers_on_hole'"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(dir / "pictures"));
}

}  // namespace
}  // namespace ringcal
