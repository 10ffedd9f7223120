// Files that claim more than they hold, or are not files: refused at once, naming the file,
// before any library allocates what they claim or blocks on them (issue 21's classes).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>
#include <string>

#include "common/files.h"
#include "common/status.h"
#include "common/text_limits.h"
#include "io/dataset.h"
#include "io/exports.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "pipeline/session.h"
#include "test_util.h"

namespace ringcal {
namespace {

const char* kHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

TEST(HostileInput, APipeIsNeverOpenedAsAScanAnImageOrAnIntrinsicsFile) {
  test::TempDir dir;
  for (const char* name : {"scan.pcd", "scan.bin", "image.png", "camera.yaml"}) {
    SCOPED_TRACE(name);
    const auto path = dir / name;
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << std::strerror(errno);
    // Each would block forever in open() waiting for a writer.
    const Status refused = std::string(name) == "image.png"     ? ReadImage(path).status()
                           : std::string(name) == "camera.yaml" ? ReadIntrinsics(path).status()
                                                                : ReadScan(path).status();
    EXPECT_NE(refused.message().find(name), std::string::npos) << refused.message();
    EXPECT_EQ(refused.code(), StatusCode::kNotAFile) << refused.message();
  }
}

// Files larger than ringcal reads (sparse here: nothing is written) are refused by their size, by
// every reader, before a byte is read: a valid PCD header in front of 2 GiB of points too.
TEST(HostileInput, AFileLargerThanRingcalReadsIsRefusedByEveryReaderBeforeItIsRead) {
  test::TempDir dir;
  for (const char* name : {"scan.pcd", "scan.bin", "image.png", "camera.yaml", "dataset.yaml"}) {
    SCOPED_TRACE(name);
    const auto path = dir / name;
    test::WriteText(path, std::string(kHeader) + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n");
    std::filesystem::resize_file(path, kMaxInputFileBytes + 4096);
    const std::string n = name;
    const Status refused = n == "image.png"      ? ReadImage(path).status()
                           : n == "camera.yaml"  ? ReadIntrinsics(path).status()
                           : n == "dataset.yaml" ? ReadDatasetManifest(path).status()
                                                 : ReadScan(path).status();
    EXPECT_NE(refused.message().find(name), std::string::npos) << refused.message();
    EXPECT_EQ(refused.code(), StatusCode::kTooLarge) << refused.message();
    // The limit, for the user to read.
    EXPECT_NE(refused.message().find(std::to_string(kMaxInputFileBytes >> 20) + " MiB"),
              std::string::npos)
        << refused.message();
  }
}

TEST(HostileInput, APcdClaimingMorePointsThanItsBodyHoldsIsRefusedBeforePclReadsIt) {
  test::TempDir dir;
  // 300 million points claimed by a file of a few hundred bytes (PCL would allocate 3.6 GB).
  test::WriteText(dir / "ascii.pcd", std::string(kHeader) +
                                         "WIDTH 300000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                                         "POINTS 300000000\nDATA ascii\n1 2 3\n4 5 6\n");
  auto ascii = ReadScan(dir / "ascii.pcd");
  ASSERT_FALSE(ascii.ok());
  EXPECT_EQ(ascii.code(), StatusCode::kInconsistent) << ascii.message();
  EXPECT_NE(ascii.message().find("300000000 points"), std::string::npos) << ascii.message();
  EXPECT_NE(ascii.message().find("ascii.pcd"), std::string::npos) << ascii.message();
  // A compressed body that says it unpacks to 4 GB for a header of 10 points.
  std::string compressed = std::string(kHeader) +
                           "WIDTH 10\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 10\n"
                           "DATA binary_compressed\n";
  const uint32_t sizes[2] = {16, 4000000000u};
  compressed.append(reinterpret_cast<const char*>(sizes), sizeof(sizes));
  compressed.append(16, '\x01');
  test::WriteText(dir / "lzf.pcd", compressed);
  auto lzf = ReadScan(dir / "lzf.pcd");
  ASSERT_FALSE(lzf.ok());
  EXPECT_EQ(lzf.code(), StatusCode::kInconsistent) << lzf.message();
  EXPECT_NE(lzf.message().find("4000000000 uncompressed"), std::string::npos) << lzf.message();
}

TEST(HostileInput, ValuesBeyondAnyRigAreRefusedNotTurnedInfinite) {
  test::TempDir dir;
  // A float64 coordinate of 1e300 would become an infinite float.
  test::WriteText(dir / "far.pcd",
                  "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\n"
                  "COUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                  "POINTS 2\nDATA ascii\n1 2 3\n1e300 0 0\n");
  auto far = ReadScan(dir / "far.pcd");
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.code(), StatusCode::kBadValue) << far.message();
  // A result whose translation would make its inverse overflow (export --inverse wrote -inf).
  test::WriteText(dir / "huge.json",
                  R"({"format": "ringcal-result/1", "T_camera_lidar": [[1, 0, 0, 1e308],)"
                  R"( [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})");
  auto huge = ReadResult(dir / "huge.json");
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.code(), StatusCode::kBadValue) << huge.message();
}

TEST(HostileInput, AValidPcdWithALongCommentedHeaderIsRead) {
  test::TempDir dir;
  std::string text = "# .PCD v0.7\n";
  for (int i = 0; i < 200; ++i) text += "# a comment line of about forty bytes, kept\n";
  text +=
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n";
  ASSERT_GT(text.size(), 8000u);
  test::WriteText(dir / "commented.pcd", text);
  auto scan = ReadScan(dir / "commented.pcd");
  ASSERT_TRUE(scan.ok()) << scan.message();
  ASSERT_EQ(scan->points.size(), 2u);
  EXPECT_EQ(scan->points[1].z, 6.0f);
}

// A result's YAML expanded through aliases is walked with a depth and a size limit.
TEST(HostileInput, ResultsThatRecurseOrExpandThroughAliasesAreRefused) {
  test::TempDir dir;
  test::WriteText(dir / "loop.yaml", "format: ringcal-result/1\nloop: &x [ *x ]\n");
  auto loop = ReadResult(dir / "loop.yaml");
  ASSERT_FALSE(loop.ok());
  EXPECT_EQ(loop.code(), StatusCode::kTooLarge) << loop.message();
  // Nine levels of ten aliases each: a billion values from under a kilobyte.
  std::string laughs =
      "format: ringcal-result/1\na0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", " : "") + prev;
    laughs += "]\n";
  }
  ASSERT_LT(laughs.size(), 1000u);
  test::WriteText(dir / "laughs.yaml", laughs);
  auto bomb = ReadResult(dir / "laughs.yaml");
  ASSERT_FALSE(bomb.ok());
  EXPECT_EQ(bomb.code(), StatusCode::kTooLarge) << bomb.message();
  EXPECT_NE(bomb.message().find("laughs.yaml"), std::string::npos) << bomb.message();
}

TEST(HostileInput, DeeplyNestedJsonAndYamlAreRefusedBeforeTheParser) {
  test::TempDir dir;
  const std::string deep =
      "{\"format\": \"ringcal-result/1\", \"translation\": " + std::string(200000, '[') +
      std::string(200000, ']') + "}";
  test::WriteText(dir / "deep.json", deep);
  auto json = ReadResult(dir / "deep.json");
  ASSERT_FALSE(json.ok());
  EXPECT_EQ(json.code(), StatusCode::kTooLarge) << json.message();
  EXPECT_NE(json.message().find("nested 200001 levels deep"), std::string::npos) << json.message();
  test::WriteText(dir / "deep.yaml", "x: " + std::string(100000, '[') + std::string(100000, ']'));
  auto yaml = ReadResult(dir / "deep.yaml");
  ASSERT_FALSE(yaml.ok());
  EXPECT_EQ(yaml.code(), StatusCode::kTooLarge) << yaml.message();
  // Quotes, escapes, apostrophes in words and comments are not nesting.
  EXPECT_EQ(BracketNesting(R"({"a": "[[[[\"[[", "b": [1, {"c": 2}]})"), 3u);
  EXPECT_EQ(BracketNesting("name: O'Neil [x]\n# [[[[ a comment\nq: '[[it''s]]'\n"), 1u);
}

TEST(HostileInput, PoseIdsThatWouldNameFilesElsewhereAreRefusedNamingTheManifest) {
  for (const std::string& id :
       std::vector<std::string>{"../../x", "/abs/path", "a/b", ".hidden", "caf\xc3\xa9", "\xff\xfe",
                                std::string(65, 'p')}) {
    SCOPED_TRACE(id);
    test::TempDir dir;
    test::WriteText(dir / "dataset.yaml",
                    "format: ringcal-dataset/1\ntarget: {outer_radius: 0.33, "
                    "inner_radius: 0.23}\nposes:\n  - {id: \"" +
                        id + "\", image: a.png, scans: [a.pcd]}\n");
    auto d = ReadDatasetManifest(dir.path(), nullptr);
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.message().find("dataset.yaml"), std::string::npos) << d.message();
    EXPECT_NE(d.message().find("poses[0].id"), std::string::npos) << d.message();
    EXPECT_EQ(d.code(), StatusCode::kBadValue) << d.message();
  }
  std::string why;
  EXPECT_TRUE(IsValidPoseId("pose-17_b.2", &why)) << why;
}

TEST(HostileInput, OnlyARegularFileIsReplacedByAWrite) {
  test::TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  std::filesystem::create_directory(dir / "folder");
  for (const char* name : {"pipe", "folder"}) {
    const Status s = WriteFileAtomically(dir / name, "text");
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_EQ(s.code(), StatusCode::kNotAFile) << s.message();
  }
  EXPECT_TRUE(std::filesystem::is_fifo(dir / "pipe"));
  EXPECT_TRUE(std::filesystem::is_directory(dir / "folder"));
  ASSERT_TRUE(WriteFileAtomically(dir / "file.txt", "old").ok());
  ASSERT_TRUE(WriteFileAtomically(dir / "file.txt", "new").ok());
  EXPECT_EQ(test::ReadText(dir / "file.txt"), "new");
}

TEST(HostileInput, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
  const auto sample = test::DataDir() / "../../resources/sample";
  auto session = pipeline::Session::Open(sample, {}, {}, nullptr);
  ASSERT_TRUE(session.ok()) << session.message();
  const auto inputs = session->InputFiles();
  // The manifest, 7 images, their scans and camera.yaml.
  ASSERT_GE(inputs.size(), 1u + 7 * 2 + 1);
  // The dataset's own files, reached another way, are inputs.
  for (const std::string name :
       {"dataset.yaml", "p01/image.png", "p03/../p02/scan_000.pcd", "camera.yaml"}) {
    const Status s = CheckOutputs({"/tmp/ringcal-out.json", sample / name}, inputs);
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_EQ(s.code(), StatusCode::kWouldOverwrite) << s.message();
    EXPECT_NE(s.message().find("input"), std::string::npos) << s.message();  // which of the two
  }
  const Status twice = CheckOutputs({"out/same.json", "out/./same.json"}, inputs);
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.code(), StatusCode::kWouldOverwrite) << twice.message();
  EXPECT_NE(twice.message().find("two outputs"), std::string::npos) << twice.message();
  EXPECT_TRUE(CheckOutputs({"out/result.json", "out/calib.txt"}, inputs).ok());
}

TEST(HostileInput, AHugeFrameNameIsRefusedNotMatchedByARecursiveRegex) {
  ExportOptions o;
  o.camera_frame = std::string(50000, 'a');
  std::string why;
  StatusCode code = StatusCode::kOk;
  EXPECT_FALSE(o.Check(&why, &code));
  EXPECT_EQ(code, StatusCode::kBadValue) << why;
  EXPECT_NE(why.find("up to 256 characters"), std::string::npos) << why;  // the limit
  EXPECT_LT(why.size(), 200u);  // the name is shown cut short
  o.camera_frame = "base_link/camera_optical_frame";
  EXPECT_TRUE(o.Check(&why)) << why;
  o.camera_frame = "9camera";
  EXPECT_FALSE(o.Check(&why));
}

}  // namespace
}  // namespace ringcal
