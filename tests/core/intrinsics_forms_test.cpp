// The intrinsics file forms users have, each with its lens model: the same lens written in each
// reads the same; the refusals name the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "common/status.h"
#include "io/intrinsics_io.h"
#include "test_util.h"

namespace ringcal {
namespace {

// One fisheye lens in each of the four forms (the values of the real recording's camera).
const char* kOpenCv = R"(%YAML:1.0
---
image_width: 1920
image_height: 1208
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1176.93, 0., 962.275, 0., 1177.72, 612.725, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 4
   dt: d
   data: [ -0.0540096, -0.0784275, 0.0959641, -0.0515253 ]
distortion_model: equidistant
)";
const char* kRosCalibration = R"(image_width: 1920
image_height: 1208
camera_name: front
camera_matrix:
  rows: 3
  cols: 3
  data: [1176.93, 0, 962.275, 0, 1177.72, 612.725, 0, 0, 1]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [-0.0540096, -0.0784275, 0.0959641, -0.0515253]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
)";
// `ros2 topic echo --once /camera_info`, block lists and small letters.
const char* kRos2Message = R"(header:
  stamp:
    sec: 1
    nanosec: 0
  frame_id: camera
height: 1208
width: 1920
distortion_model: fisheye
d:
- -0.0540096
- -0.0784275
- 0.0959641
- -0.0515253
k:
- 1176.93
- 0.0
- 962.275
- 0.0
- 1177.72
- 612.725
- 0.0
- 0.0
- 1.0
r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
binning_x: 0
---
)";
const char* kKalibr = R"(cam0:
  cam_overlaps: []
  camera_model: pinhole
  distortion_coeffs: [-0.0540096, -0.0784275, 0.0959641, -0.0515253]
  distortion_model: equidistant
  intrinsics: [1176.93, 1177.72, 962.275, 612.725]
  resolution: [1920, 1208]
  rostopic: /cam0/image_raw
)";

StatusOr<Intrinsics> Read(const test::TempDir& dir, const std::string& name,
                          const std::string& text) {
  test::WriteText(dir / name, text);
  return ReadIntrinsics(dir / name);
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

void ExpectSameLens(const Intrinsics& a, const Intrinsics& b) {
  EXPECT_EQ(a.lens, b.lens);
  for (auto [x, y] : {std::pair{a.fx, b.fx}, {a.fy, b.fy}, {a.cx, b.cx}, {a.cy, b.cy}})
    EXPECT_NEAR(x, y, 1e-9);
  ASSERT_EQ(a.distortion.size(), b.distortion.size());
  for (size_t i = 0; i < a.distortion.size(); ++i)
    EXPECT_NEAR(a.distortion[i], b.distortion[i], 1e-9);
  EXPECT_EQ(a.image_width, b.image_width);
  EXPECT_EQ(a.image_height, b.image_height);
}

TEST(IntrinsicsForms, TheSameFisheyeInEachFormReadsTheSame) {
  test::TempDir dir;
  auto opencv = Read(dir, "opencv.yaml", kOpenCv);
  ASSERT_TRUE(opencv.ok()) << opencv.message();
  EXPECT_EQ(opencv->lens, LensModel::kFisheye);
  EXPECT_EQ(opencv->fx, 1176.93);
  EXPECT_EQ(opencv->cy, 612.725);
  EXPECT_EQ(opencv->distortion[3], -0.0515253);
  EXPECT_EQ(opencv->image_width, 1920);
  for (auto [name, text] : {std::pair{"ros.yaml", kRosCalibration},
                            {"ros2_echo.yaml", kRos2Message},
                            {"camchain.yaml", kKalibr}}) {
    SCOPED_TRACE(name);
    auto k = Read(dir, name, text);
    ASSERT_TRUE(k.ok()) << k.message();
    ExpectSameLens(*k, *opencv);
  }
  // And the real recording's file, a `rostopic echo` dump of ROS 1 (K, D in capitals).
  auto real = ReadIntrinsics(test::DataDir() / "acfr-vlp16" / "camera_info.yaml");
  ASSERT_TRUE(real.ok()) << real.message();
  EXPECT_EQ(real->lens, LensModel::kFisheye);
  ExpectSameLens(*real, *opencv);
}

TEST(IntrinsicsForms, WrittenAndReadAgainKeepsTheLens) {
  test::TempDir dir;
  auto k = Read(dir, "in.yaml", kKalibr);
  ASSERT_TRUE(k.ok()) << k.message();
  ASSERT_TRUE(WriteIntrinsicsOpenCv(*k, dir / "out.yaml").ok());
  auto again = ReadIntrinsics(dir / "out.yaml");
  ASSERT_TRUE(again.ok()) << again.message();
  ExpectSameLens(*again, *k);
  // OpenCV's calibration sample marks a fisheye with a flag instead.
  std::string flagged = kOpenCv;
  flagged.replace(flagged.find("distortion_model: equidistant"), 29, "fisheye_model: 1");
  auto sample = Read(dir, "sample.yaml", flagged);
  ASSERT_TRUE(sample.ok()) << sample.message();
  EXPECT_EQ(sample->lens, LensModel::kFisheye);
}

TEST(IntrinsicsForms, AKalibrChainsOnlyCameraIsReadWhateverItsName) {
  test::TempDir dir;
  auto cam1 = Read(dir, "cam1.yaml", Replaced(kKalibr, "cam0:", "cam1:"));
  ASSERT_TRUE(cam1.ok()) << cam1.message();
  EXPECT_EQ(cam1->fx, 1176.93);
  std::string two = Replaced(kKalibr, "cam0:", "cam1:");
  two += Replaced(Replaced(kKalibr, "cam0:", "cam2:"), "1176.93, 1177.72", "900, 900");
  auto unclear = Read(dir, "two.yaml", two);
  ASSERT_FALSE(unclear.ok());
  EXPECT_EQ(unclear.code(), StatusCode::kNotFound) << unclear.message();  // which one, not said
  EXPECT_NE(unclear.message().find("cam0"), std::string::npos) << unclear.message();
  auto with_cam0 = Read(dir, "with_cam0.yaml", two + kKalibr);
  ASSERT_TRUE(with_cam0.ok()) << with_cam0.message();
  EXPECT_EQ(with_cam0->fx, 1176.93);
}

TEST(IntrinsicsForms, PinholeModelsKeepTheirCoefficients) {
  test::TempDir dir;
  std::string rational = kRosCalibration;
  rational.replace(rational.find("distortion_model: equidistant"), 29,
                   "distortion_model: rational_polynomial");
  rational.replace(rational.find("cols: 4"), 7, "cols: 8");
  rational.replace(rational.find("-0.0515253]"), 11, "-0.0515253, 0.1, 0.01, 0.001, 0.0001]");
  auto k = Read(dir, "rational.yaml", rational);
  ASSERT_TRUE(k.ok()) << k.message();
  EXPECT_EQ(k->lens, LensModel::kPinhole);
  ASSERT_EQ(k->distortion.size(), 8u);
  EXPECT_EQ(k->distortion[7], 0.0001);
  std::string radtan = kKalibr;
  radtan.replace(radtan.find("equidistant"), 11, "radtan");
  auto r = Read(dir, "radtan.yaml", radtan);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->lens, LensModel::kPinhole);
  EXPECT_EQ(r->distortion.size(), 4u);  // k1 k2 p1 p2, OpenCV's order too
}

// Each refusal names the file and the key (or the form it could not recognise).
void ExpectRefused(const std::string& text, const std::string& key) {
  test::TempDir dir;
  auto k = Read(dir, "bad.yaml", text);
  ASSERT_FALSE(k.ok()) << text;
  EXPECT_NE(k.message().find("bad.yaml"), std::string::npos) << k.message();
  EXPECT_NE(k.message().find(key), std::string::npos) << k.message();
}

TEST(IntrinsicsForms, UnknownModelsAndWrongCountsAreRefusedNamingTheKey) {
  ExpectRefused(Replaced(kRosCalibration, "equidistant", "omni_radtan"), "distortion_model");
  ExpectRefused(Replaced(kRos2Message, "fisheye", "plumb_bob_x"), "distortion_model");
  // Five coefficients are not a fisheye's four.
  ExpectRefused(Replaced(kRos2Message, "- 0.0959641\n", "- 0.0959641\n- 0.1\n"),
                "distortion_model");
  ExpectRefused(Replaced(kKalibr, "camera_model: pinhole", "camera_model: omni"),
                "cam0.camera_model");
  ExpectRefused(Replaced(kKalibr, "[1176.93, 1177.72, 962.275, 612.725]", "[1176.93, 1177.72]"),
                "cam0.intrinsics");
  ExpectRefused(Replaced(kKalibr, "resolution: [1920, 1208]", "resolution: [1920.5, 1208]"),
                "cam0.resolution");
  ExpectRefused(Replaced(kOpenCv, "distortion_model: equidistant", "distortion_model: 3"),
                "distortion_model");
  ExpectRefused(Replaced(kRos2Message, "- 1176.93\n", ""), "'k'");
  ExpectRefused("focal: 500\ncentre: [320, 240]\n", "camera_matrix");
}

}  // namespace
}  // namespace ringcal
