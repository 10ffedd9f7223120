// simulate -> calibrate -> evaluate through the binary, and the calibrations that cannot be done.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <regex>

#include "cli_run.h"
#include "io/exports.h"
#include "io/image_io.h"
#include "io/result.h"
#include "region_scenes.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

TEST(CalibrateCli, SimulateCalibrateEvaluate) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  ASSERT_EQ(test::Ringcal("simulate " + ds.string() + " --seed 21 --scans 5", dir).code, 0);
  const auto result = dir / "result.yaml";
  const test::CliRun c = test::Ringcal("calibrate " + ds.string() + " -o " + result.string() +
                                           " --export kitti:" + (dir / "calib.txt").string(),
                                       dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("T_camera_lidar"), std::string::npos);
  EXPECT_NE(c.out.find("1-sigma"), std::string::npos);
  EXPECT_NE(c.out.find("p08"), std::string::npos) << c.out;
  auto r = ReadResult(result);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->poses.size(), 8u);
  EXPECT_TRUE(r->covariance.has_value());
  auto kitti = TransformFromExport(ExportFormat::kKitti, test::ReadText(dir / "calib.txt"));
  ASSERT_TRUE(kitti.ok());
  EXPECT_LT(TranslationDistance(*kitti, r->T_camera_lidar), 1e-9);

  const test::CliRun e =
      test::Ringcal("evaluate " + result.string() + " " + (ds / "ground_truth.json").string(), dir);
  ASSERT_EQ(e.code, 0) << e.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(e.out, m, std::regex("translation error: ([0-9.]+) mm"))) << e.out;
  EXPECT_LT(std::stod(m[1]), 20.0);
  ASSERT_TRUE(std::regex_search(e.out, m, std::regex("rotation error: +([0-9.]+) deg"))) << e.out;
  EXPECT_LT(std::stod(m[1]), 0.4);

  const test::CliRun o = test::Ringcal(
      "overlay " + ds.string() + " " + result.string() + " -o " + (dir / "overlay").string(), dir);
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* id : {"p01", "p08"})
    EXPECT_TRUE(fs::exists(dir / "overlay" / (std::string(id) + ".png")));
}

// A dataset without intrinsics: they are estimated from the target (two-focal by default), and
// the result carries them.
TEST(CalibrateCli, IntrinsicsFromTheTargetWhenNoneAreGiven) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  ASSERT_EQ(test::Ringcal("simulate " + ds.string() + " --seed 3 --poses 10 --scans 3", dir).code,
            0);
  fs::remove(ds / "camera.yaml");
  std::string manifest = test::ReadText(ds / "dataset.yaml");
  manifest = std::regex_replace(manifest, std::regex(".*intrinsics: camera.yaml\n"), "");
  test::WriteText(ds / "dataset.yaml", manifest);
  const auto truth = ReadResult(ds / "ground_truth.json");
  ASSERT_TRUE(truth.ok() && truth->intrinsics);

  const auto result = dir / "result.json";
  // Without the limit: the intrinsics are under test here, not the precision gate.
  test::CliRun c =
      test::Ringcal("calibrate " + ds.string() + " --max-sigma 0 -o " + result.string(), dir);
  ASSERT_EQ(c.code, 0) << c.err;
  // The default: the rings' two-focal estimate, then refined with the lidar's circles (joint).
  EXPECT_NE(c.out.find("camera intrinsics estimated from the target (two-focal, the rings alone, "
                       "10 views"),
            std::string::npos)
      << c.out;
  EXPECT_NE(c.out.find("intrinsics [px] (joint):"), std::string::npos) << c.out;
  auto r = ReadResult(result);
  ASSERT_TRUE(r.ok() && r->intrinsics && r->intrinsics_sigma) << r.message();
  EXPECT_EQ(r->camera_model, IntrinsicsSource::kJoint);
  // This set: the rings alone are 0.7 % and 4 px off and the transform 48 mm; with the lidar
  // 0.07 % and 0.8 px, 8 mm.
  EXPECT_NEAR(r->intrinsics->fx, truth->intrinsics->fx, 0.003 * truth->intrinsics->fx);
  EXPECT_NEAR(r->intrinsics->fy, truth->intrinsics->fy, 0.003 * truth->intrinsics->fy);
  EXPECT_LT(std::hypot(r->intrinsics->cx - truth->intrinsics->cx,
                       r->intrinsics->cy - truth->intrinsics->cy),
            2.0);
  for (int i = 0; i < 4; ++i) {  // a 1-sigma of each, small but not nothing
    EXPECT_GT((*r->intrinsics_sigma)(i), 0.01) << i;
    EXPECT_LT((*r->intrinsics_sigma)(i), 3.0) << i;
  }
  EXPECT_LT(TranslationDistance(r->T_camera_lidar, truth->T_camera_lidar), 0.02);

  // The rings alone, asked for.
  c = test::Ringcal("calibrate " + ds.string() + " --max-sigma 0 -o " + result.string() +
                        " --camera-model two-focal",
                    dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("intrinsics [px] (two-focal):"), std::string::npos) << c.out;
  r = ReadResult(result);
  ASSERT_TRUE(r.ok() && r->intrinsics) << r.message();
  EXPECT_EQ(r->camera_model, IntrinsicsSource::kTwoFocal);
  EXPECT_NEAR(r->intrinsics->fx, truth->intrinsics->fx, 0.02 * truth->intrinsics->fx);
  EXPECT_NEAR(r->intrinsics->fy, truth->intrinsics->fy, 0.02 * truth->intrinsics->fy);
  EXPECT_LT(TranslationDistance(r->T_camera_lidar, truth->T_camera_lidar), 0.1);

  // One focal length with the principal point held at the image centre, on a camera with fx 1.8 %
  // from fy and its principal point 4 px off the centre: the estimate is printed with its held
  // principal point, and the poses then disagree by far more than their detections allow (every
  // ring's depth and place off alike), which is refused, no result written.
  fs::remove(result);
  c = test::Ringcal("calibrate " + ds.string() + " -o " + result.string() +
                        " --camera-model one-focal --principal-point centre",
                    dir);
  EXPECT_EQ(c.code, 3) << c.err;
  EXPECT_NE(c.out.find("cx 319.50 (held)"), std::string::npos) << c.out;
  EXPECT_NE(c.err.find("calibration refused [disagrees]: "), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(result));

  // Bad principal points and a given model without a file are refused before any work.
  for (const char* bad :
       {"--principal-point 3,x", "--principal-point given", "--camera-model given"}) {
    c = test::Ringcal("calibrate " + ds.string() + " -o " + result.string() + " " + bad, dir);
    EXPECT_EQ(c.code, 2) << bad;
    EXPECT_FALSE(c.err.empty()) << bad;
  }
}

TEST(CalibrateCli, DetectWritesEveryPosesDetections) {
  test::TempDir dir;
  const test::CliRun d =
      test::Ringcal("detect " + (test::DataDir() / "../../resources/sample").string() + " -o " +
                        (dir / "det.json").string(),
                    dir);
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find("8 of 8 poses usable"), std::string::npos) << d.out;
  const std::string json = test::ReadText(dir / "det.json");
  EXPECT_NE(json.find("ringcal-detections/1"), std::string::npos);
  EXPECT_NE(json.find("\"layers_on_hole\": 4"), std::string::npos);
  EXPECT_NE(json.find("outer_ellipse"), std::string::npos);
  // The parsed document held by name: a range-for over a member of a temporary outlives it
  // (AddressSanitizer's heap-use-after-free, packaging/sanitize.sh).
  const nlohmann::json doc = nlohmann::json::parse(json);
  for (const auto& pose : doc["poses"]) {
    EXPECT_TRUE(pose["lidar"]["notes"].is_array());
    EXPECT_NEAR(pose["camera"]["inner_radius_measured"].get<double>(), 0.23, 0.001);
  }
}

TEST(CalibrateCli, WritesAReportWithEveryPoseAndItsOverlay) {
  test::TempDir dir;
  const std::string sample = (test::DataDir() / "../../resources/sample").string();
  const test::CliRun c =
      test::Ringcal("calibrate " + sample + " --reject p03 -o " + (dir / "r.json").string() +
                        " --report " + (dir / "report.html").string(),
                    dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("report written to"), std::string::npos) << c.out;
  const std::string html = test::ReadText(dir / "report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
  // The transform as the result file has it, in the summary the CLI printed.
  const auto r = ReadResult(dir / "r.json");
  ASSERT_TRUE(r.ok()) << r.message();
  char t[64];
  std::snprintf(t, sizeof t, "% .4f", r->T_camera_lidar.translation().x());
  EXPECT_NE(html.find(t), std::string::npos) << t;
  size_t pictures = 0;
  for (size_t at = html.find("data:image/jpeg;base64,"); at != std::string::npos;
       at = html.find("data:image/jpeg;base64,", at + 1))
    ++pictures;
  EXPECT_EQ(pictures, 8u);
  for (const char* id : {"p01", "p02", "p04", "p08"})
    EXPECT_NE(html.find(std::string("<b>") + id + "</b>: used"), std::string::npos) << id;
  EXPECT_NE(html.find("<b>p03</b>: <span class=\"bad\">not used: rejected by the operator"),
            std::string::npos);
}

TEST(CalibrateCli, AReportThatCannotBeWrittenIsRefusedBeforeTheSolve) {
  test::TempDir dir;
  const std::string sample = (test::DataDir() / "../../resources/sample").string();
  for (const std::string report : {"report.txt", "missing/report.html"}) {
    const test::CliRun c =
        test::Ringcal("calibrate " + sample + " -o " + (dir / "r.json").string() + " --report " +
                          (dir / report).string(),
                      dir);
    EXPECT_EQ(c.code, 2) << report;
    EXPECT_NE(c.err.find("--report"), std::string::npos) << c.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "r.json")) << "a result written for " << report;
  }
}

TEST(CalibrateCli, AWrongInnerRadiusInTheManifestIsToldPerPose) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  std::filesystem::copy(test::DataDir() / "../../resources/sample", ds,
                        std::filesystem::copy_options::recursive);
  std::string manifest = test::ReadText(ds / "dataset.yaml");
  const std::string right = "inner_radius: 0.23";
  ASSERT_NE(manifest.find(right), std::string::npos);
  manifest.replace(manifest.find(right), right.size(), "inner_radius: 0.25");
  test::WriteText(ds / "dataset.yaml", manifest);
  const test::CliRun d =
      test::Ringcal("detect " + ds.string() + " -o " + (dir / "det.json").string(), dir);
  ASSERT_EQ(d.code, 0) << d.err;
  const auto det = nlohmann::json::parse(test::ReadText(dir / "det.json"));
  for (const auto& pose : det["poses"]) {
    EXPECT_FALSE(pose["camera"]["usable"].get<bool>());
    EXPECT_NE(pose["camera"]["verdict"].get<std::string>().find("radii misfit"), std::string::npos);
    EXPECT_NEAR(pose["camera"]["inner_radius_measured"].get<double>(), 0.23, 0.001);
  }
  const test::CliRun c =
      test::Ringcal("calibrate " + ds.string() + " -o " + (dir / "r.json").string(), dir);
  EXPECT_EQ(c.code, 3) << c.out << c.err;
  EXPECT_NE((c.out + c.err).find("radii misfit"), std::string::npos) << c.out << c.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
}

// Two rings in a pose's image: the pose is turned down until the manifest gives it a region of
// interest around one of them, which `detect` then reports and `calibrate` uses.
TEST(CalibrateCli, ARegionOfInterestInTheManifestPicksTheRing) {
  test::TempDir dir, ds;
  cv::Rect first, second;
  test::SampleWithTwoRings(ds, &first, &second);
  const std::string det = (dir / "det.json").string();
  test::CliRun d = test::Ringcal("detect " + ds.path().string() + " -o " + det, dir);
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find("7 of 8 poses usable"), std::string::npos) << d.out;
  EXPECT_NE(test::ReadText(det).find("2 rings in view"), std::string::npos);

  std::string manifest = test::ReadText(ds / "dataset.yaml");
  const std::string p01 = "p01/scan_004.pcd]\n";
  ASSERT_NE(manifest.find(p01), std::string::npos);
  const std::string roi = "[" + std::to_string(first.x) + ", " + std::to_string(first.y) + ", " +
                          std::to_string(first.width) + ", " + std::to_string(first.height) + "]";
  manifest.insert(manifest.find(p01) + p01.size(), "    image_roi: " + roi + "\n");
  test::WriteText(ds / "dataset.yaml", manifest);
  d = test::Ringcal("detect " + ds.path().string() + " -o " + det, dir);
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.out.find("8 of 8 poses usable"), std::string::npos) << d.out << d.err;
  const auto pose = nlohmann::json::parse(test::ReadText(det))["poses"][0];
  EXPECT_EQ(pose["camera"]["image_roi"],
            nlohmann::json({first.x, first.y, first.width, first.height}));
  EXPECT_EQ(d.err.find("unknown key"), std::string::npos) << d.err;

  const test::CliRun c =
      test::Ringcal("calibrate " + ds.path().string() + " -o " + (dir / "r.json").string() +
                        " --report " + (dir / "report.html").string(),
                    dir);
  ASSERT_EQ(c.code, 0) << c.err;
  auto r = ReadResult(dir / "r.json");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_TRUE(r->poses[0].used) << r->poses[0].reason;
  // The report tells the region, and the overlay frames it in violet, just outside its pixels.
  const std::string told = "camera region: " + std::to_string(first.width) + " x " +
                           std::to_string(first.height) + " px at (" + std::to_string(first.x) +
                           ", " + std::to_string(first.y) + ")";
  EXPECT_NE(test::ReadText(dir / "report.html").find(told), std::string::npos) << told;
  const test::CliRun o =
      test::Ringcal("overlay " + ds.path().string() + " " + (dir / "r.json").string() + " -o " +
                        (dir / "overlay").string(),
                    dir);
  ASSERT_EQ(o.code, 0) << o.err;
  const auto picture = ReadImage(dir / "overlay" / "p01.png", ImageColor::kColor);
  ASSERT_TRUE(picture.ok()) << picture.message();
  const cv::Vec3b frame = picture->at<cv::Vec3b>(first.y - 1, first.x + 2);
  EXPECT_TRUE(frame[0] > 150 && frame[1] < 130 && frame[2] > 100) << frame;
}

TEST(CalibrateCli, MismatchedPairsAreReportedUnused) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  ASSERT_EQ(
      test::Ringcal(
          "simulate " + ds.string() + " --seed 5 --poses 10 --scans 3 --fault mismatched=2", dir)
          .code,
      0);
  const test::CliRun c =
      test::Ringcal("calibrate " + ds.string() + " -o " + (dir / "r.json").string(), dir);
  ASSERT_EQ(c.code, 0) << c.err;
  auto r = ReadResult(dir / "r.json");
  auto truth = ReadResult(ds / "ground_truth.json");
  ASSERT_TRUE(r.ok() && truth.ok());
  for (size_t i = 0; i < r->poses.size(); ++i)
    EXPECT_EQ(r->poses[i].used, truth->poses[i].used)
        << r->poses[i].id << ": " << r->poses[i].reason;
}

TEST(CalibrateCli, NotPossibleExitsThreeAndWritesNoResult) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  ASSERT_EQ(test::Ringcal("simulate " + ds.string() + " --seed 6 --poses 4 --scans 2", dir).code,
            0);
  // Two poses left.
  const test::CliRun two = test::Ringcal(
      "calibrate " + ds.string() + " --reject p01,p02 -o " + (dir / "r.json").string(), dir);
  EXPECT_EQ(two.code, 3) << two.err;
  EXPECT_NE(two.err.find("add poses"), std::string::npos) << two.err;
  EXPECT_FALSE(fs::exists(dir / "r.json"));
  // Every pose fails detection: the images show no ring.
  for (const char* id : {"p01", "p02", "p03", "p04"})
    fs::copy_file(test::BadDir() / "images/good_reference.png", ds / id / "image.png",
                  fs::copy_options::overwrite_existing);
  const test::CliRun none =
      test::Ringcal("calibrate " + ds.string() + " -o " + (dir / "r.json").string(), dir);
  EXPECT_EQ(none.code, 3) << none.err;
  EXPECT_NE(none.err.find("no ring"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir / "r.json"));
}

TEST(CalibrateCli, BadInputExitsTwo) {
  test::TempDir dir;
  const auto ds = dir / "ds";
  ASSERT_EQ(test::Ringcal(
                "simulate " + ds.string() + " --seed 7 --poses 3 --scans 1 --no-intrinsics", dir)
                .code,
            0);
  const test::CliRun no_k =
      test::Ringcal("calibrate " + ds.string() + " --camera-model given", dir);
  EXPECT_EQ(no_k.code, 2);
  EXPECT_NE(no_k.err.find("intrinsics"), std::string::npos) << no_k.err;
  const test::CliRun bad_id = test::Ringcal(
      "calibrate " + ds.string() + " --intrinsics " + (dir / "missing.yaml").string(), dir);
  EXPECT_EQ(bad_id.code, 2);
  EXPECT_NE(bad_id.err.find("missing.yaml"), std::string::npos) << bad_id.err;
  const test::CliRun bad_reject = test::Ringcal(
      "calibrate " + (test::DataDir() / "../../resources/sample").string() + " --reject p99", dir);
  EXPECT_EQ(bad_reject.code, 2);
  EXPECT_NE(bad_reject.err.find("p99"), std::string::npos);
}

TEST(CalibrateCli, ADatasetThatDoesNotExistIsNotFound) {
  test::TempDir dir;
  const fs::path missing = dir / "no_such_dataset";
  const test::CliRun c =
      test::Ringcal("calibrate " + missing.string() + " -o " + (dir / "r.json").string(), dir);
  EXPECT_EQ(c.code, 2) << c.err;
  EXPECT_EQ(c.err.rfind("ringcal: error [not_found]: ", 0), 0u) << c.err;
  EXPECT_NE(c.err.find(missing.string()), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(dir / "r.json"));
}

}  // namespace
}  // namespace ringcal
