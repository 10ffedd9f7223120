#include "common/files.h"

#include <gtest/gtest.h>

#include "common/status.h"
#include "test_util.h"

namespace ringcal {
namespace {

TEST(Files, AtomicWriteReplacesWholeFileAndLeavesNoTemporary) {
  test::TempDir dir;
  const auto path = dir / "out.txt";
  ASSERT_TRUE(WriteFileAtomically(path, "first").ok());
  ASSERT_TRUE(WriteFileAtomically(path, "second version").ok());
  EXPECT_EQ(test::ReadText(path), "second version");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(Files, AtomicWriteIntoMissingFolderFailsAndNamesTheFile) {
  test::TempDir dir;
  const Status s = WriteFileAtomically(dir / "no/such/folder/out.txt", "x");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kNotFound) << s.message();
  EXPECT_NE(s.message().find("out.txt"), std::string::npos);
}

TEST(Files, ReadMissingFileNamesIt) {
  auto r = ReadFileBytes("/nonexistent/ringcal/file.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("/nonexistent/ringcal/file.yaml"), std::string::npos);
  EXPECT_EQ(r.code(), StatusCode::kNotFound) << r.message();
}

// A path the system will not look at is unreadable, not missing: a loop of links here (a folder
// that may not be searched is the other case, which root, running the tests, can always search).
TEST(Files, ALoopOfLinksIsUnreadableNotMissing) {
  test::TempDir dir;
  std::filesystem::create_symlink(dir / "b", dir / "a");
  std::filesystem::create_symlink(dir / "a", dir / "b");
  auto loop = ReadFileBytes(dir / "a");
  ASSERT_FALSE(loop.ok());
  EXPECT_EQ(loop.code(), StatusCode::kUnreadable) << loop.message();
  EXPECT_NE(loop.message().find("a'"), std::string::npos) << loop.message();
  // Through a file where a folder should be: not there.
  test::WriteText(dir / "f", "x");
  EXPECT_EQ(ReadFileBytes(dir / "f" / "g").code(), StatusCode::kNotFound);
}

// A file larger than ringcal reads is refused by its size before a byte is read (a sparse file:
// the test writes nothing).
TEST(Files, AFileLargerThanRingcalReadsIsRefusedNamingItAndItsSize) {
  test::TempDir dir;
  const std::filesystem::path big = dir / "huge.pcd";
  test::WriteText(big, "x");
  std::filesystem::resize_file(big, kMaxInputFileBytes + 1);
  const Status s = CheckRegularFile(big);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("huge.pcd"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(std::to_string(kMaxInputFileBytes >> 20)), std::string::npos);
  EXPECT_EQ(s.code(), StatusCode::kTooLarge) << s.message();
  EXPECT_EQ(ReadFileBytes(big).code(), StatusCode::kTooLarge);
  std::filesystem::resize_file(big, 1000);
  EXPECT_TRUE(CheckRegularFile(big).ok());
}

TEST(Files, LowerExtension) {
  EXPECT_EQ(LowerExtension("a/B.PCD"), ".pcd");
  EXPECT_EQ(LowerExtension("noext"), "");
}

}  // namespace
}  // namespace ringcal
