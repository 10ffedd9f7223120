#include "io/exports.h"

#include <gtest/gtest.h>

#include <opencv2/core/persistence.hpp>
#include <sstream>

#include "test_util.h"

namespace ringcal {
namespace {

double MaxDiff(const Rigid3& a, const Rigid3& b) {
  return (a.Matrix() - b.Matrix()).cwiseAbs().maxCoeff();
}

struct Case {
  ExportFormat format;
  bool inverse;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << ToString(c.format) << (c.inverse ? " inverse" : "");
}

class ExportRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(ExportRoundTrip, WriteParseBackGivesTheSameTransform) {
  test::TempDir dir;
  const CalibrationResult r = test::SampleResult();
  ExportOptions o;
  o.inverse = GetParam().inverse;
  const auto path = dir / DefaultExportFileName(GetParam().format);
  ASSERT_TRUE(WriteExport(GetParam().format, r, path, o).ok());
  auto T = TransformFromExport(GetParam().format, test::ReadText(path), o);
  ASSERT_TRUE(T.ok()) << T.message();
  EXPECT_LT(MaxDiff(*T, r.T_camera_lidar), 1e-9) << test::ReadText(path);
}

INSTANTIATE_TEST_SUITE_P(
    EveryFormat, ExportRoundTrip,
    ::testing::Values(Case{ExportFormat::kOpenCv, false}, Case{ExportFormat::kKitti, false},
                      Case{ExportFormat::kRos, false}, Case{ExportFormat::kRos, true},
                      Case{ExportFormat::kUrdf, false}, Case{ExportFormat::kUrdf, true},
                      Case{ExportFormat::kAutoware, false}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return ToString(param_info.param.format) + (param_info.param.inverse ? "Inverse" : "");
    });

Eigen::Matrix4d ReadCvMatrix(const std::string& path, const char* key) {
  cv::FileStorage fs(path, cv::FileStorage::READ);
  EXPECT_TRUE(fs.isOpened());
  cv::Mat m;
  fs[key] >> m;
  Eigen::Matrix4d e = Eigen::Matrix4d::Zero();
  if (m.rows == 4 && m.cols == 4)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) e(i, j) = m.at<double>(i, j);
  return e;
}

TEST(Exports, OpenCvExportReadsBackWithCvFileStorage) {
  test::TempDir dir;
  const CalibrationResult r = test::SampleResult();
  ASSERT_TRUE(WriteExport(ExportFormat::kOpenCv, r, dir / "t.yaml").ok());
  const std::string path = (dir / "t.yaml").string();
  EXPECT_LT(
      (ReadCvMatrix(path, "T_camera_lidar") - r.T_camera_lidar.Matrix()).cwiseAbs().maxCoeff(),
      1e-12);
  cv::FileStorage fs(path, cv::FileStorage::READ);
  cv::Mat k, d;
  fs["camera_matrix"] >> k;
  fs["distortion_coefficients"] >> d;
  EXPECT_EQ(k.at<double>(0, 0), r.intrinsics->fx);
  EXPECT_EQ(d.at<double>(0, 0), r.intrinsics->distortion[0]);
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
  EXPECT_EQ(static_cast<int>(fs["image_height"]), 480);
}

TEST(Exports, AutowareHoldsTheInverseTransform) {
  test::TempDir dir;
  const CalibrationResult r = test::SampleResult();
  ASSERT_TRUE(WriteExport(ExportFormat::kAutoware, r, dir / "a.yaml").ok());
  const Eigen::Matrix4d m = ReadCvMatrix((dir / "a.yaml").string(), "CameraExtrinsicMat");
  EXPECT_LT((m - r.T_camera_lidar.Inverse().Matrix()).cwiseAbs().maxCoeff(), 1e-12);
  cv::FileStorage fs((dir / "a.yaml").string(), cv::FileStorage::READ);
  EXPECT_EQ(static_cast<std::string>(fs["DistModel"]), "plumb_bob");
  cv::Mat k;
  fs["CameraMat"] >> k;
  EXPECT_EQ(k.at<double>(1, 1), r.intrinsics->fy);
}

// A text claiming a matrix of 10^10 values is refused before OpenCV allocates it (it would ask for
// 80 GB), and one of another shape is refused by name.
TEST(Exports, AnOpenCvTextClaimingAHugeMatrixIsRefusedBeforeItIsRead) {
  const std::string huge =
      "%YAML:1.0\nT_camera_lidar: !!opencv-matrix\n  rows: 100000\n  cols: 100000\n  dt: d\n"
      "  data: [ 1. ]\n";
  auto T = TransformFromExport(ExportFormat::kOpenCv, huge);
  ASSERT_FALSE(T.ok());
  EXPECT_NE(T.message().find("T_camera_lidar"), std::string::npos) << T.message();
  const std::string small =
      "%YAML:1.0\nT_camera_lidar: !!opencv-matrix\n  rows: 2\n  cols: 2\n  dt: d\n"
      "  data: [ 1., 0., 0., 1. ]\n";
  EXPECT_FALSE(TransformFromExport(ExportFormat::kOpenCv, small).ok());
}

TEST(Exports, KittiHasNineRotationAndThreeTranslationValues) {
  auto text = ExportToText(ExportFormat::kKitti, test::SampleResult());
  ASSERT_TRUE(text.ok());
  std::istringstream in(*text);
  std::string line;
  int r = 0, t = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    double v;
    int n = 0;
    while (ls >> v) ++n;
    if (key == "R:") r = n;
    if (key == "T:") t = n;
  }
  EXPECT_EQ(r, 9);
  EXPECT_EQ(t, 3);
}

TEST(Exports, RosLinesAgreeAndNameTheFrames) {
  ExportOptions o;
  o.camera_frame = "cam0_optical";
  o.lidar_frame = "velodyne";
  auto text = ExportToText(ExportFormat::kRos, test::SampleResult(), o);
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text->find("--frame-id cam0_optical --child-frame-id velodyne"), std::string::npos);
  EXPECT_NE(text->find("rosrun tf2_ros static_transform_publisher"), std::string::npos);
  EXPECT_NE(text->find(" cam0_optical velodyne\n"), std::string::npos);
  EXPECT_NE(text->find("<node pkg=\"tf2_ros\""), std::string::npos);
  auto T = TransformFromExport(ExportFormat::kRos, *text, o);
  ASSERT_TRUE(T.ok()) << T.message();
  EXPECT_LT(MaxDiff(*T, test::SampleResult().T_camera_lidar), 1e-9);
  // With other frame names the direction cannot be told: an error, not a guess.
  EXPECT_FALSE(TransformFromExport(ExportFormat::kRos, *text).ok());
}

TEST(Exports, RejectsBadFrameNamesAndBadRequests) {
  ExportOptions o;
  o.lidar_frame = "lidar frame";
  EXPECT_FALSE(ExportToText(ExportFormat::kUrdf, test::SampleResult(), o).ok());
  o.lidar_frame = o.camera_frame;
  EXPECT_FALSE(ExportToText(ExportFormat::kRos, test::SampleResult(), o).ok());
  EXPECT_FALSE(ParseExportRequest("kitti").ok());
  EXPECT_FALSE(ParseExportRequest("matlab:x.m").ok());
  auto ok = ParseExportRequest("urdf:out/joint.urdf");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->format, ExportFormat::kUrdf);
  EXPECT_EQ(ok->path, "out/joint.urdf");
}

TEST(Exports, FormatDoubleRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-17, 1e300, 0.0, 123456789.123456789})
    EXPECT_EQ(std::strtod(exports::FormatDouble(v).c_str(), nullptr), v);
}

}  // namespace
}  // namespace ringcal
