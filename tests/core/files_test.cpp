#include "common/files.h"

#include <gtest/gtest.h>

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
  EXPECT_NE(s.message().find("out.txt"), std::string::npos);
}

TEST(Files, ReadMissingFileNamesIt) {
  auto r = ReadFileBytes("/nonexistent/ringcal/file.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("/nonexistent/ringcal/file.yaml"), std::string::npos);
  EXPECT_NE(r.message().find("does not exist"), std::string::npos);
}

TEST(Files, LowerExtension) {
  EXPECT_EQ(LowerExtension("a/B.PCD"), ".pcd");
  EXPECT_EQ(LowerExtension("noext"), "");
}

}  // namespace
}  // namespace ringcal
