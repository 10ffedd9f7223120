// Every reader, given a bad file from tests/data/bad/, returns an error that names the file and
// says what is wrong: no crash, no exception.
#include <gtest/gtest.h>

#include <cctype>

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
  std::string file;    // below tests/data/bad/
  std::string reason;  // a piece of the expected message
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

std::string Read(Reader reader, const fs::path& path) {
  switch (reader) {
    case Reader::kManifest:
      return ReadDatasetManifest(path).message();
    case Reader::kScan:
      return ReadScan(path).message();
    case Reader::kImage:
      return ReadImage(path).message();
    case Reader::kIntrinsics:
      return ReadIntrinsics(path).message();
    case Reader::kResult:
      return ReadResult(path).message();
  }
  return "";
}

void ExpectRejected(Reader reader, const BadCase& c) {
  const fs::path path = test::BadDir() / c.file;
  ASSERT_TRUE(fs::exists(path) || c.file.find("missing") != std::string::npos) << path;
  std::string message;
  ASSERT_NO_THROW(message = Read(reader, path));
  ASSERT_FALSE(message.empty()) << c.file << " was accepted";
  EXPECT_NE(message.find(fs::path(c.file).filename().string()), std::string::npos)
      << "the message does not name the file: " << message;
  EXPECT_NE(message.find(c.reason), std::string::npos)
      << c.file << ": expected '" << c.reason << "' in: " << message;
}

class BadManifest : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadManifest, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kManifest, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadManifest,
    ::testing::Values(BadCase{"manifests/not_yaml/dataset.yaml", "not valid YAML"},
                      BadCase{"manifests/wrong_format/dataset.yaml", "ringcal-dataset/9"},
                      BadCase{"manifests/no_format/dataset.yaml", "'format' is missing"},
                      BadCase{"manifests/radius_not_number/dataset.yaml", "target.outer_radius"},
                      BadCase{"manifests/inner_not_smaller/dataset.yaml", "must be smaller"},
                      BadCase{"manifests/negative_radius/dataset.yaml", "positive"},
                      BadCase{"manifests/duplicate_ids/dataset.yaml", "used twice"},
                      BadCase{"manifests/path_outside/dataset.yaml", "outside the dataset folder"},
                      BadCase{"manifests/absolute_path/dataset.yaml", "absolute path"},
                      BadCase{"manifests/no_poses/dataset.yaml", "'poses' is missing"},
                      BadCase{"manifests/poses_not_list/dataset.yaml", "list of poses"},
                      BadCase{"manifests/empty_scans/dataset.yaml", "'scans' is empty"},
                      BadCase{"manifests/image_size_text/dataset.yaml", "camera.image_width"},
                      BadCase{"manifests/layers_list/dataset.yaml", "lidar.layers"},
                      BadCase{"manifests/missing_intrinsics/dataset.yaml",
                              "camera.yaml' does not exist"},
                      BadCase{"manifests/empty_file/dataset.yaml", "not a YAML mapping"},
                      BadCase{"manifests/missing_folder/dataset.yaml", "does not exist"}),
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
        BadCase{"scans/ascii_count_mismatch.pcd", "header says 10 points"},
        BadCase{"scans/empty.pcd", "empty (0 points)"}, BadCase{"scans/no_xyz.pcd", "no x, y, z"},
        BadCase{"scans/inf.pcd", "infinite coordinate"}, BadCase{"scans/all_nan.pcd", "all NaN"},
        BadCase{"scans/garbage.pcd", "not a readable PCD"},
        BadCase{"scans/binary_truncated.pcd", "truncated"},
        BadCase{"scans/compressed_corrupt.pcd", "do not match the file and its header"},
        BadCase{"scans/compressed_truncated.pcd", "truncated"},
        BadCase{"scans/negative_layer.pcd", "layer index"},
        BadCase{"scans/header_only.pcd", "not a readable PCD"},
        BadCase{"scans/zero_bytes.pcd", "empty"},
        BadCase{"scans/kitti_bad_size.bin", "not a multiple of 16"},
        BadCase{"scans/kitti_empty.bin", "empty"},
        BadCase{"scans/kitti_inf.bin", "infinite coordinate"}, BadCase{"scans/garbage.ply", "PLY"},
        BadCase{"scans/not_ply.ply", "PLY"},
        // Found by tests/fuzz: PCL allocated 48 GB for the count, and copied from an empty buffer.
        BadCase{"scans/ply_negative_count.ply", "has the count '-6'"},
        BadCase{"scans/ply_claims_billions.ply",
                "PLY header claims more records than its 12 bytes"},
        BadCase{"scans/compressed_points_without_width.pcd", "compressed body's sizes"},
        BadCase{"scans/size_overflows.pcd", "bad SIZE '42222222222222"},
        BadCase{"scans/ply_records_without_properties.ply", "header line 4 is not format"},
        BadCase{"scans/unknown.xyz", "unknown scan format"},
        BadCase{"scans/missing.pcd", "does not exist"}),
    CaseName);

class BadImage : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadImage, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kImage, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadImage,
    ::testing::Values(BadCase{"images/truncated.png", "cannot decode"},
                      BadCase{"images/not_an_image.png", "not an image ringcal reads"},
                      BadCase{"images/huge_claim.png", "header claims 30000 x 30000"},
                      BadCase{"images/huge_claim.jpg", "header claims 30000 x 30000"},
                      BadCase{"images/huge_claim.bmp", "header claims 30000 x 30000"},
                      BadCase{"images/huge_claim.pgm", "header claims 30000 x 30000"},
                      BadCase{"images/empty.jpg", "empty"},
                      BadCase{"images/missing.png", "does not exist"}),
    CaseName);

class BadIntrinsics : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadIntrinsics, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kIntrinsics, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadIntrinsics,
    ::testing::Values(
        BadCase{"intrinsics/opencv_matrix_2x2.yaml", "3x3"},
        // Found by tests/fuzz: OpenCV allocated 48 GB for the claimed columns.
        BadCase{"intrinsics/opencv_matrix_huge_claim.yaml", "whole numbers"},
        BadCase{"intrinsics/opencv_matrix_billion_columns.yaml", "claims 3x1000000000 values"},
        BadCase{"intrinsics/opencv_no_camera_matrix.yaml", "'camera_matrix' is missing"},
        BadCase{"intrinsics/opencv_negative_focal.yaml", "positive"},
        BadCase{"intrinsics/opencv_bad_distortion_count.yaml", "4, 5, 8, 12 or 14"},
        BadCase{"intrinsics/opencv_syntax.yaml", "OpenCV cannot parse"},
        BadCase{"intrinsics/ros_missing_matrix.yaml", "'camera_matrix' is missing"},
        BadCase{"intrinsics/ros_data_not_numbers.yaml", "list of numbers"},
        BadCase{"intrinsics/ros_rows_mismatch.yaml", "does not match"},
        BadCase{"intrinsics/ros_unknown_model.yaml", "omni_radtan' is not supported"},
        BadCase{"intrinsics/ros_nan_focal.yaml", "NaN"},
        BadCase{"intrinsics/ros_matrix_without_data.yaml", "a list 'data'"}),
    CaseName);

class BadResult : public ::testing::TestWithParam<BadCase> {};
TEST_P(BadResult, IsRejectedWithTheFileAndTheReason) {
  ExpectRejected(Reader::kResult, GetParam());
}
INSTANTIATE_TEST_SUITE_P(
    Files, BadResult,
    ::testing::Values(BadCase{"results/truncated.json", "not valid JSON"},
                      BadCase{"results/wrong_format.json", "ringcal-result/7"},
                      BadCase{"results/not_rotation.json", "not orthonormal"},
                      BadCase{"results/matrix_3x4.json", "4x4"},
                      BadCase{"results/nan_value.json", "not valid JSON"},
                      BadCase{"results/number_overflow.json", "number overflow"},
                      BadCase{"results/string_in_matrix.json", "not a finite number"},
                      BadCase{"results/translation_disagrees.json", "disagrees"},
                      BadCase{"results/pose_used_not_bool.json", "true or false"},
                      BadCase{"results/covariance_5x5.json", "6x6"},
                      BadCase{"results/intrinsics_sigma_negative.json", "0 or more"},
                      BadCase{"results/yaml_syntax.yaml", "not valid YAML"},
                      BadCase{"results/yaml_nan.yaml", "not a finite number"}),
    CaseName);

}  // namespace
}  // namespace ringcal
