// Every reader, given a bad file from tests/data/bad/, returns an error that names the file and
// says what is wrong (its code, and the values the user must read): no crash, no exception.
#include <gtest/gtest.h>

#include <cctype>
#include <utility>

#include "common/status.h"
#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

struct BadCase {
  BadCase(std::string file_, StatusCode code_, std::string detail_ = "")
      : file(std::move(file_)), code(code_), detail(std::move(detail_)) {}
  std::string file;  // below tests/data/bad/
  StatusCode code;   // the kind of fault
  // A value the message must show besides the file's name (a key, a count, a format), if any.
  std::string detail;
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.file;
}

// Test names from the file names: "scans/garbage.pcd" -> scans_garbage_pcd.
std::string CaseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.file;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

enum class Reader { kManifest, kScan, kImage, kIntrinsics, kResult };

Status Read(Reader reader, const fs::path& path) {
  switch (reader) {
    case Reader::kManifest:
      return ReadDatasetManifest(path).status();
    case Reader::kScan:
      return ReadScan(path).status();
    case Reader::kImage:
      return ReadImage(path).status();
    case Reader::kIntrinsics:
      return ReadIntrinsics(path).status();
    case Reader::kResult:
      return ReadResult(path).status();
  }
  return Status::Ok();
}

void ExpectRejected(Reader reader, const BadCase& c) {
  const fs::path path = test::BadDir() / c.file;
  ASSERT_TRUE(fs::exists(path) || c.file.find("missing") != std::string::npos) << path;
  Status status;
  ASSERT_NO_THROW(status = Read(reader, path));
  ASSERT_FALSE(status.ok()) << c.file << " was accepted";
  const std::string& message = status.message();
  EXPECT_EQ(status.code(), c.code) << c.file << ": " << StatusCodeName(status.code())
                                   << ", expected " << StatusCodeName(c.code) << ": " << message;
  EXPECT_NE(message.find(fs::path(c.file).filename().string()), std::string::npos)
      << "the message does not name the file: " << message;
  if (!c.detail.empty()) {
    EXPECT_NE(message.find(c.detail), std::string::npos)
        << c.file << ": expected '" << c.detail << "' in: " << message;
  }
}

class BadManifest : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadManifest, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kManifest, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadManifest,
    ::testing::Values(
        BadCase{"manifests/not_yaml/dataset.yaml", StatusCode::kMalformed},
        BadCase{"manifests/wrong_format/dataset.yaml", StatusCode::kUnsupported,
                "ringcal-dataset/9"},
        BadCase{"manifests/no_format/dataset.yaml", StatusCode::kNotFound, "'format'"},
        BadCase{"manifests/radius_not_number/dataset.yaml", StatusCode::kBadValue,
                "target.outer_radius"},
        BadCase{"manifests/inner_not_smaller/dataset.yaml", StatusCode::kBadValue},
        BadCase{"manifests/negative_radius/dataset.yaml", StatusCode::kBadValue},
        BadCase{"manifests/duplicate_ids/dataset.yaml", StatusCode::kInconsistent},
        BadCase{"manifests/path_outside/dataset.yaml", StatusCode::kBadValue},
        BadCase{"manifests/absolute_path/dataset.yaml", StatusCode::kBadValue},
        BadCase{"manifests/no_poses/dataset.yaml", StatusCode::kNotFound, "'poses'"},
        BadCase{"manifests/poses_not_list/dataset.yaml", StatusCode::kBadValue},
        BadCase{"manifests/empty_scans/dataset.yaml", StatusCode::kBadValue, "'scans'"},
        BadCase{"manifests/image_size_text/dataset.yaml", StatusCode::kBadValue,
                "camera.image_width"},
        BadCase{"manifests/layers_list/dataset.yaml", StatusCode::kBadValue, "lidar.layers"},
        BadCase{"manifests/missing_intrinsics/dataset.yaml", StatusCode::kNotFound, "camera.yaml"},
        BadCase{"manifests/empty_file/dataset.yaml", StatusCode::kMalformed},
        BadCase{"manifests/missing_folder/dataset.yaml", StatusCode::kNotFound}),
    CaseName);

// A pose's image or scan that is not there fails that pose when it is detected (the session
// says so, and `ringcal check` refuses the dataset), not the whole dataset.
TEST(BadManifest, AMissingPoseFileIsAWarningNamingIt) {
  for (const auto& [folder, file] : {std::pair{"missing_image", "nothere.png' does not exist"},
                                     std::pair{"missing_scan", "scan_2.pcd' does not exist"}}) {
    std::vector<std::string> warnings;
    auto dataset = ReadDatasetManifest(test::BadDir() / "manifests" / folder, &warnings);
    ASSERT_TRUE(dataset.ok()) << folder << ": " << dataset.message();
    std::string all;
    for (const std::string& w : warnings) all += w + "\n";
    EXPECT_NE(all.find(file), std::string::npos) << folder << ": " << all;
  }
}

class BadScan : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadScan, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kScan, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadScan,
    ::testing::Values(
        BadCase{"scans/ascii_count_mismatch.pcd", StatusCode::kInconsistent, "10 points"},
        BadCase{"scans/empty.pcd", StatusCode::kBadValue},
        BadCase{"scans/no_xyz.pcd", StatusCode::kNotFound},
        BadCase{"scans/inf.pcd", StatusCode::kBadValue},
        BadCase{"scans/all_nan.pcd", StatusCode::kBadValue},
        BadCase{"scans/garbage.pcd", StatusCode::kMalformed},
        // The header claims 100 points, more than the body holds: refused before PCL reads it.
        BadCase{"scans/binary_truncated.pcd", StatusCode::kInconsistent, "100 points"},
        BadCase{"scans/compressed_corrupt.pcd", StatusCode::kInconsistent},
        BadCase{"scans/compressed_truncated.pcd", StatusCode::kMalformed},
        BadCase{"scans/negative_layer.pcd", StatusCode::kBadValue},
        BadCase{"scans/header_only.pcd", StatusCode::kMalformed},
        BadCase{"scans/zero_bytes.pcd", StatusCode::kMalformed},
        BadCase{"scans/kitti_bad_size.bin", StatusCode::kMalformed, "not a multiple of 16"},
        BadCase{"scans/kitti_empty.bin", StatusCode::kBadValue},
        BadCase{"scans/kitti_inf.bin", StatusCode::kBadValue},
        BadCase{"scans/garbage.ply", StatusCode::kInconsistent},
        BadCase{"scans/not_ply.ply", StatusCode::kMalformed},
        // Found by tests/fuzz: PCL allocated 48 GB for the count, and copied from an empty buffer.
        BadCase{"scans/ply_negative_count.ply", StatusCode::kMalformed, "the count '-6'"},
        BadCase{"scans/ply_claims_billions.ply", StatusCode::kInconsistent, "12 bytes"},
        BadCase{"scans/compressed_points_without_width.pcd", StatusCode::kInconsistent},
        BadCase{"scans/size_overflows.pcd", StatusCode::kMalformed, "SIZE '42222222222222"},
        BadCase{"scans/ply_records_without_properties.ply", StatusCode::kMalformed,
                "header line 4"},
        BadCase{"scans/unknown.xyz", StatusCode::kUnsupported},
        BadCase{"scans/missing.pcd", StatusCode::kNotFound}),
    CaseName);

class BadImage : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadImage, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kImage, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadImage,
    ::testing::Values(BadCase{"images/truncated.png", StatusCode::kMalformed},
                      BadCase{"images/not_an_image.png", StatusCode::kMalformed},
                      BadCase{"images/huge_claim.png", StatusCode::kTooLarge, "30000 x 30000"},
                      BadCase{"images/huge_claim.jpg", StatusCode::kTooLarge, "30000 x 30000"},
                      BadCase{"images/huge_claim.bmp", StatusCode::kTooLarge, "30000 x 30000"},
                      BadCase{"images/huge_claim.pgm", StatusCode::kTooLarge, "30000 x 30000"},
                      BadCase{"images/empty.jpg", StatusCode::kMalformed},
                      BadCase{"images/missing.png", StatusCode::kNotFound}),
    CaseName);

class BadIntrinsics : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadIntrinsics, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kIntrinsics, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadIntrinsics,
    ::testing::Values(
        BadCase{"intrinsics/opencv_matrix_2x2.yaml", StatusCode::kBadValue, "3x3"},
        // Found by tests/fuzz: OpenCV allocated 48 GB for the claimed columns.
        BadCase{"intrinsics/opencv_matrix_huge_claim.yaml", StatusCode::kBadValue},
        BadCase{"intrinsics/opencv_matrix_billion_columns.yaml", StatusCode::kTooLarge,
                "3x1000000000"},
        BadCase{"intrinsics/opencv_no_camera_matrix.yaml", StatusCode::kNotFound,
                "'camera_matrix'"},
        BadCase{"intrinsics/opencv_negative_focal.yaml", StatusCode::kBadValue},
        BadCase{"intrinsics/opencv_bad_distortion_count.yaml", StatusCode::kBadValue,
                "4, 5, 8, 12 or 14"},
        BadCase{"intrinsics/opencv_syntax.yaml", StatusCode::kMalformed},
        BadCase{"intrinsics/ros_missing_matrix.yaml", StatusCode::kNotFound, "'camera_matrix'"},
        BadCase{"intrinsics/ros_data_not_numbers.yaml", StatusCode::kBadValue},
        BadCase{"intrinsics/ros_rows_mismatch.yaml", StatusCode::kInconsistent},
        BadCase{"intrinsics/ros_unknown_model.yaml", StatusCode::kUnsupported, "'omni_radtan'"},
        BadCase{"intrinsics/ros_nan_focal.yaml", StatusCode::kBadValue},
        BadCase{"intrinsics/ros_matrix_without_data.yaml", StatusCode::kBadValue, "'data'"}),
    CaseName);

class BadResult : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadResult, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kResult, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadResult,
    ::testing::Values(BadCase{"results/truncated.json", StatusCode::kMalformed},
                      BadCase{"results/wrong_format.json", StatusCode::kUnsupported,
                              "ringcal-result/7"},
                      BadCase{"results/not_rotation.json", StatusCode::kBadValue},
                      BadCase{"results/matrix_3x4.json", StatusCode::kBadValue, "4x4"},
                      BadCase{"results/nan_value.json", StatusCode::kMalformed},
                      BadCase{"results/number_overflow.json", StatusCode::kMalformed},
                      BadCase{"results/string_in_matrix.json", StatusCode::kBadValue},
                      BadCase{"results/translation_disagrees.json", StatusCode::kInconsistent},
                      BadCase{"results/pose_used_not_bool.json", StatusCode::kBadValue},
                      BadCase{"results/covariance_5x5.json", StatusCode::kBadValue, "6x6"},
                      BadCase{"results/intrinsics_sigma_negative.json", StatusCode::kBadValue},
                      BadCase{"results/yaml_syntax.yaml", StatusCode::kMalformed},
                      BadCase{"results/yaml_nan.yaml", StatusCode::kBadValue}),
    CaseName);

}  // namespace
}  // namespace ringcal
