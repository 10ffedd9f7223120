#include "io/dataset.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

const char* kManifest = R"(format: ringcal-dataset/1
target:
  outer_radius: 0.33
  inner_radius: 0.23
  board_width: 1.0
  board_height: 1.2
camera:
  intrinsics: camera.yaml
  image_width: 640
  image_height: 480
lidar:
  layers: 4
  vendor: ibeo
poses:
  - id: p01
    image: p01/image.png
    scans:
      - p01/scan_000.pcd
      - p01/scan_001.pcd
  - id: p02
    image: p02/image.png
    scans: [p02/scan_000.pcd]
    note: handheld
)";

void MakeFiles(const test::TempDir& dir) {
  for (const char* f : {"camera.yaml", "p01/image.png", "p01/scan_000.pcd", "p01/scan_001.pcd",
                        "p02/image.png", "p02/scan_000.pcd"})
    test::WriteText(dir / f, "x");
}

TEST(Dataset, ReadsTheContractExampleAndWarnsOnUnknownKeys) {
  test::TempDir dir;
  MakeFiles(dir);
  test::WriteText(dir / "dataset.yaml", kManifest);
  std::vector<std::string> warnings;
  auto d = ReadDatasetManifest(dir.path(), &warnings);
  ASSERT_TRUE(d.ok()) << d.message();
  EXPECT_DOUBLE_EQ(d->target.outer_radius, 0.33);
  EXPECT_DOUBLE_EQ(d->target.inner_radius, 0.23);
  EXPECT_DOUBLE_EQ(*d->target.board_height, 1.2);
  EXPECT_EQ(d->camera.intrinsics, "camera.yaml");
  EXPECT_EQ(*d->camera.image_width, 640);
  EXPECT_EQ(*d->lidar.layers, 4);
  ASSERT_EQ(d->poses.size(), 2u);
  EXPECT_EQ(d->poses[0].scans.size(), 2u);
  EXPECT_EQ(d->poses[1].scans[0], "p02/scan_000.pcd");
  EXPECT_EQ(d->Resolve(d->poses[1].image), dir.path() / "p02/image.png");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("lidar.vendor"), std::string::npos);
  EXPECT_NE(warnings[1].find("poses[1].note"), std::string::npos);
}

TEST(Dataset, WriteThenReadGivesTheSameDataset) {
  test::TempDir dir;
  MakeFiles(dir);
  test::WriteText(dir / "dataset.yaml", kManifest);
  auto d = ReadDatasetManifest(dir / "dataset.yaml");
  ASSERT_TRUE(d.ok()) << d.message();
  ASSERT_TRUE(WriteDatasetManifest(*d, dir / "copy.yaml").ok());
  std::vector<std::string> warnings;
  auto again = ReadDatasetManifest(dir / "copy.yaml", &warnings);
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(again->poses.size(), d->poses.size());
  for (size_t i = 0; i < d->poses.size(); ++i) {
    EXPECT_EQ(again->poses[i].id, d->poses[i].id);
    EXPECT_EQ(again->poses[i].image, d->poses[i].image);
    EXPECT_EQ(again->poses[i].scans, d->poses[i].scans);
  }
  EXPECT_EQ(again->target.board_width, d->target.board_width);
  EXPECT_EQ(again->camera.intrinsics, d->camera.intrinsics);
  EXPECT_EQ(again->lidar.layers, d->lidar.layers);
}

TEST(Dataset, PairsAFolderWithoutManifestByStem) {
  test::TempDir dir;
  for (const char* f : {"a.png", "a.pcd", "b.jpg", "b_000.pcd", "b_001.pcd", "c.png", "d.pcd"})
    test::WriteText(dir / f, "x");
  std::vector<std::string> warnings;
  auto d = OpenDataset(dir.path(), &warnings);
  ASSERT_TRUE(d.ok()) << d.message();
  ASSERT_EQ(d->poses.size(), 2u);
  EXPECT_EQ(d->poses[0].id, "a");
  EXPECT_EQ(d->poses[0].scans, std::vector<std::string>{"a.pcd"});
  EXPECT_EQ(d->poses[1].id, "b");
  EXPECT_EQ(d->poses[1].scans, (std::vector<std::string>{"b_000.pcd", "b_001.pcd"}));
  std::string all;
  for (const auto& w : warnings) all += w + "\n";
  EXPECT_NE(all.find("c.png"), std::string::npos) << all;
  EXPECT_NE(all.find("d.pcd"), std::string::npos) << all;
  // and the pairing can be written out as a manifest and read back
  ASSERT_TRUE(WriteDatasetManifest(*d, dir / "dataset.yaml").ok());
  auto read = OpenDataset(dir.path());
  ASSERT_TRUE(read.ok()) << read.message();
  EXPECT_EQ(read->poses.size(), 2u);
}

TEST(Dataset, PairingDoesNotGiveALongerStemsScanToAShorterStem) {
  test::TempDir dir;
  for (const char* f : {"p1.png", "p1.pcd", "p1_2.png", "p1_2.pcd"}) test::WriteText(dir / f, "x");
  auto d = PairDatasetByStem(dir.path());
  ASSERT_TRUE(d.ok()) << d.message();
  ASSERT_EQ(d->poses.size(), 2u);
  EXPECT_EQ(d->poses[0].scans, std::vector<std::string>{"p1.pcd"});
  EXPECT_EQ(d->poses[1].scans, std::vector<std::string>{"p1_2.pcd"});
}

}  // namespace
}  // namespace ringcal
