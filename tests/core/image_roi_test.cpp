// A pose's region of interest in its image: read from and written to the manifest and the
// session file, and what it does to the camera's search (the sample with a second ring pasted
// beside the first).
#include <gtest/gtest.h>

#include <algorithm>

#include "common/status.h"
#include "io/dataset.h"
#include "pipeline/overlay.h"
#include "pipeline/session.h"
#include "pipeline/session_file.h"
#include "region_scenes.h"
#include "test_util.h"

namespace ringcal {
namespace {

ImageRoi Roi(const cv::Rect& r) {
  return {r.x, r.y, r.width, r.height};
}

TEST(ImageRoi, PicksOneOfTwoRingsInView) {
  test::TempDir dir;
  cv::Rect first, second;
  test::SampleWithTwoRings(dir, &first, &second);
  auto clean = pipeline::Session::Open(test::DataDir() / "../../resources/sample", {}, {}, nullptr);
  ASSERT_TRUE(clean.ok());
  clean->Detect();
  const Eigen::Vector3d truth = clean->poses()[0].camera.centre;

  auto session = pipeline::Session::Open(dir.path(), {}, {}, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  session->Detect();
  const std::string two = session->poses()[0].Verdict();
  EXPECT_EQ(session->poses()[0].Code(), ReasonCode::kSeveralTargets) << two;
  EXPECT_EQ(session->poses()[0].Side(), "camera") << two;
  // Both rings are given, for the workbench to outline.
  const auto& rings = session->poses()[0].camera.rings_in_view;
  ASSERT_EQ(rings.size(), 2u);
  for (const cv::Rect& r : {first, second})
    EXPECT_TRUE(std::any_of(rings.begin(), rings.end(), [&](const Ellipse& e) {
      return r.contains(cv::Point(static_cast<int>(e.centre.x()), static_cast<int>(e.centre.y())));
    }));

  // Around the first ring: the pose is detected again, and as on the untouched sample.
  ASSERT_TRUE(session->SetImageRoi("p01", Roi(first)));
  EXPECT_FALSE(session->poses()[0].detected);
  EXPECT_TRUE(session->poses()[1].detected);  // the other poses keep their detections
  session->Detect();
  const pipeline::PoseState& p01 = session->poses()[0];
  ASSERT_TRUE(p01.Usable()) << p01.Verdict();
  EXPECT_LT((p01.camera.centre - truth).norm(), 1e-3);

  // Around the copy: that ring, whose centre projects inside the copy's rectangle.
  ASSERT_TRUE(session->SetImageRoi("p01", Roi(second)));
  session->Detect();
  ASSERT_TRUE(session->poses()[0].camera.usable) << session->poses()[0].Verdict();
  const Eigen::Vector3d c = session->poses()[0].camera.centre;
  const double fx = session->intrinsics().fx, cx = session->intrinsics().cx;
  const double u = fx * c.x() / c.z() + cx;
  EXPECT_GT(u, second.x);
  EXPECT_LT(u, second.x + second.width);

  // Off the picture: a verdict that says so.
  ASSERT_TRUE(session->SetImageRoi("p01", ImageRoi{700, 10, 50, 50}));
  session->Detect();
  const std::string off = session->poses()[0].Verdict();
  EXPECT_EQ(session->poses()[0].Code(), ReasonCode::kRegionEmpty) << off;
  EXPECT_EQ(session->poses()[0].Side(), "camera") << off;
  // Which of kRegionEmpty's cases, and the image's size, in the words only.
  EXPECT_NE(off.find("outside the 640 x 480 image"), std::string::npos) << off;

  EXPECT_FALSE(session->SetImageRoi("p99", ImageRoi{0, 0, 10, 10}));
}

TEST(ImageRoi, TheManifestKeepsIt) {
  test::TempDir dir;
  cv::Rect first, second;
  test::SampleWithTwoRings(dir, &first, &second);
  auto dataset = ReadDatasetManifest(dir.path());
  ASSERT_TRUE(dataset.ok()) << dataset.message();
  EXPECT_FALSE(dataset->poses[0].image_roi.has_value());
  dataset->poses[0].image_roi = Roi(first);
  ASSERT_TRUE(WriteDatasetManifest(*dataset, dir / "dataset.yaml").ok());
  EXPECT_NE(test::ReadText(dir / "dataset.yaml").find("image_roi: ["), std::string::npos);

  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(dir.path(), {}, {}, &warnings);
  ASSERT_TRUE(session.ok()) << session.message();
  EXPECT_TRUE(warnings.empty()) << warnings.front();  // a key of its own, not an unknown one
  ASSERT_TRUE(session->dataset().poses[0].image_roi.has_value());
  EXPECT_EQ(*session->dataset().poses[0].image_roi, Roi(first));
  EXPECT_FALSE(session->dataset().poses[1].image_roi.has_value());
  session->Detect();
  EXPECT_TRUE(session->poses()[0].Usable()) << session->poses()[0].Verdict();
}

TEST(ImageRoi, BadRegionsInTheManifestAreRefusedNamingThePose) {
  test::TempDir dir;
  test::WriteText(dir / "a.png", "x");
  test::WriteText(dir / "a.pcd", "x");
  for (const char* bad : {"[1, 2, 3]", "[-1, 0, 10, 10]", "[0, 0, 0, 10]", "[0.5, 0, 10, 10]",
                          "abc", "{x: 1}", "[0, 0, 10, .nan]", "[0, 0, 1e99, 10]"}) {
    test::WriteText(dir / "dataset.yaml",
                    std::string("format: ringcal-dataset/1\nposes:\n  - id: a\n    image: a.png\n"
                                "    scans: [a.pcd]\n    image_roi: ") +
                        bad + "\n");
    auto d = ReadDatasetManifest(dir.path());
    ASSERT_FALSE(d.ok()) << bad;
    EXPECT_NE(d.message().find("dataset.yaml"), std::string::npos) << d.message();
    EXPECT_NE(d.message().find("pose 'a'"), std::string::npos) << d.message();
    EXPECT_NE(d.message().find("image_roi"), std::string::npos) << d.message();
    EXPECT_EQ(d.code(), StatusCode::kBadValue) << d.message();
  }
}

TEST(ImageRoi, TheSessionFileKeepsRegionsAndClearedOnes) {
  test::TempDir dir;
  pipeline::SessionFile f;
  f.dataset = dir / "ds";
  f.image_rois["p01"] = ImageRoi{10, 20, 300, 200};
  f.image_rois["p02"] = std::nullopt;  // the dataset's region cleared by the operator
  f.lidar_rois["p01"] = LidarBox{{1, -2, -0.5}, {6.25, 2, 1.5}};
  f.lidar_rois["p03"] = std::nullopt;
  ASSERT_TRUE(WriteSessionFile(f, dir / "s.ringcal").ok());
  auto r = pipeline::ReadSessionFile(dir / "s.ringcal");
  ASSERT_TRUE(r.ok()) << r.message();
  ASSERT_EQ(r->image_rois.size(), 2u);
  EXPECT_EQ(r->image_rois.at("p01"), (ImageRoi{10, 20, 300, 200}));
  EXPECT_FALSE(r->image_rois.at("p02").has_value());
  ASSERT_EQ(r->lidar_rois.size(), 2u);
  EXPECT_EQ(r->lidar_rois.at("p01"), (LidarBox{{1, -2, -0.5}, {6.25, 2, 1.5}}));
  EXPECT_FALSE(r->lidar_rois.at("p03").has_value());

  test::WriteText(dir / "bad.ringcal", R"({"format": "ringcal-session/1", "dataset": "ds",
                                           "image_roi": {"p03": [1, 2, -3, 4]}})");
  auto bad = pipeline::ReadSessionFile(dir / "bad.ringcal");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("bad.ringcal"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("pose 'p03'"), std::string::npos) << bad.message();
  EXPECT_EQ(bad.code(), StatusCode::kBadValue) << bad.message();
  for (const char* box : {R"({"min": [0, 0, 0]})", R"({"min": [0, 0, 0], "max": [1, 0, 1]})",
                          R"({"min": [0, 0, 0], "max": [1, "a", 1]})", "[1, 2]"}) {
    test::WriteText(dir / "box.ringcal",
                    std::string(R"({"format": "ringcal-session/1", "dataset": "ds", )") +
                        R"("lidar_roi": {"p04": )" + box + "}}");
    auto refused = pipeline::ReadSessionFile(dir / "box.ringcal");
    ASSERT_FALSE(refused.ok()) << box;
    EXPECT_NE(refused.message().find("'lidar_roi' of pose 'p04'"), std::string::npos)
        << refused.message();
    EXPECT_EQ(refused.code(), StatusCode::kBadValue) << refused.message();
  }
}

}  // namespace
}  // namespace ringcal
