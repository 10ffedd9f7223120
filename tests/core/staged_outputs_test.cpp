// Outputs written whole or not at all (common/staged_outputs.h): a set of files appears together
// or not at all, a staging folder is only ever the run's own, and what a killed run left behind
// is cleaned by the next one without touching anything else.
#include "common/staged_outputs.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>

#include "common/files.h"
#include "common/status.h"
#include "test_util.h"

namespace ringcal {
namespace {

namespace fs = std::filesystem;

std::set<std::string> Names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A process id no process has: a child that has exited and been reaped.
pid_t DeadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

TEST(StagedOutputs, FilesAppearTogetherOnCommitAndNoneWithout) {
  test::TempDir dir;
  test::WriteText(dir / "result.json", "old result");
  {
    StagedFiles files;
    ASSERT_TRUE(files.Add(dir / "result.json", "new result").ok());
    ASSERT_TRUE(files.Add(dir / "kitti.txt", "1 0 0 0").ok());
    // The third output cannot be written: the run stops, and leaves nothing of the other two.
    EXPECT_FALSE(files.Add(dir / "no_folder" / "x.yaml", "x").ok());
  }
  EXPECT_EQ(Names(dir.path()), (std::set<std::string>{"result.json"}));
  EXPECT_EQ(test::ReadText(dir / "result.json"), "old result");

  StagedFiles files;
  ASSERT_TRUE(files.Add(dir / "result.json", "new result").ok());
  ASSERT_TRUE(files.Add(dir / "kitti.txt", "1 0 0 0").ok());
  EXPECT_EQ(test::ReadText(dir / "result.json"), "old result");  // not before the commit
  ASSERT_TRUE(files.Commit().ok());
  EXPECT_EQ(Names(dir.path()), (std::set<std::string>{"kitti.txt", "result.json"}));
  EXPECT_EQ(test::ReadText(dir / "result.json"), "new result");
}

TEST(StagedOutputs, AFolderMadeForTheOutputsGoesAgainWhenNothingIsCommitted) {
  test::TempDir dir;
  {
    StagedFiles files;
    ASSERT_TRUE(files.MakeFolder(dir / "overlays").ok());
    ASSERT_TRUE(files.Add(dir / "overlays" / "p01.png", "png").ok());
  }
  EXPECT_TRUE(Names(dir.path()).empty());
  StagedFiles files;
  ASSERT_TRUE(files.MakeFolder(dir / "overlays").ok());
  ASSERT_TRUE(files.Add(dir / "overlays" / "p01.png", "png").ok());
  ASSERT_TRUE(files.Commit().ok());
  EXPECT_EQ(Names(dir / "overlays"), (std::set<std::string>{"p01.png"}));
}

TEST(StagedOutputs, ANodeOrAFolderIsNeverReplacedAndTheCheckComesFirst) {
  test::TempDir dir;
  ASSERT_EQ(mkfifo((dir / "pipe").c_str(), 0644), 0);
  fs::create_directory(dir / "folder.json");
  for (const char* name : {"pipe", "folder.json"}) {
    const Status s = CheckWritable(dir / name);
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_EQ(s.code(), StatusCode::kNotAFile) << s.message();
    StagedFiles files;
    EXPECT_FALSE(files.Add(dir / name, "x").ok());
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_TRUE(fs::is_directory(dir / "folder.json"));
  const Status no_folder = CheckWritable(dir / "none" / "a.json");
  EXPECT_EQ(no_folder.code(), StatusCode::kNotFound) << no_folder.message();
  EXPECT_TRUE(CheckWritable(dir / "new.json").ok());
}

TEST(StagedOutputs, TemporariesOfADeadRunAreRemovedAndNothingElse) {
  test::TempDir dir;
  const pid_t dead = DeadPid();
  const std::string stale = ".result.json.tmp-" + std::to_string(dead) + "-42";
  const std::string live = ".result.json.tmp-" + std::to_string(getppid()) + "-42";
  test::WriteText(dir / stale, "half");
  fs::create_directory(dir / (".out.tmp-" + std::to_string(dead) + "-7"));  // a staging folder
  test::WriteText(dir / live, "another run's, still writing");
  for (const char* keep : {".result.json.tmp-123", ".sim.tmp", "notes.tmp-1-2", ".a.tmp-x-1"})
    test::WriteText(dir / keep, "the user's");
  WriteFileAtomically(dir / "result.json", "whole");
  EXPECT_EQ(Names(dir.path()),
            (std::set<std::string>{live, ".result.json.tmp-123", ".sim.tmp", "notes.tmp-1-2",
                                   ".a.tmp-x-1", "result.json"}));
}

TEST(StagedOutputs, AStagedFolderAppearsOnCommitAndIsOnlyEverItsOwn) {
  test::TempDir dir;
  fs::create_directory(dir / ".out.tmp");  // a folder of the user's, named like an old staging one
  test::WriteText(dir / ".out.tmp" / "keep.txt", "the user's");
  {
    StagedFolder folder(dir / "abandoned");
    ASSERT_TRUE(folder.status().ok());
    ASSERT_TRUE(WriteFileAtomically(folder.path() / "a.txt", "a").ok());
  }
  EXPECT_EQ(Names(dir.path()), (std::set<std::string>{".out.tmp"}));
  // Two runs at once into one folder name: each has a staging folder of its own.
  StagedFolder first(dir / "out/"), second(dir / "out");
  ASSERT_TRUE(first.status().ok());
  ASSERT_TRUE(second.status().ok());
  EXPECT_NE(first.path(), second.path());
  ASSERT_TRUE(WriteFileAtomically(first.path() / "a.txt", "a").ok());
  // An error inside the staging folder names the folder the user asked for.
  const Status inside = first.Unstaged(WriteFileAtomically(first.path() / "x" / "b.txt", "b"));
  EXPECT_NE(inside.message().find((dir / "out" / "x" / "b.txt").string()), std::string::npos)
      << inside.message();
  EXPECT_EQ(inside.code(), StatusCode::kNotFound) << inside.message();  // and keeps its kind
  ASSERT_TRUE(first.Commit().ok());
  EXPECT_EQ(test::ReadText(dir / "out" / "a.txt"), "a");
  EXPECT_FALSE(second.Commit().ok());  // the folder is there now, with something in it
  EXPECT_EQ(test::ReadText(dir / ".out.tmp" / "keep.txt"), "the user's");
  StagedFolder again(dir / "out");
  ASSERT_FALSE(again.status().ok());
  EXPECT_EQ(again.status().code(), StatusCode::kWouldOverwrite) << again.status().message();
}

}  // namespace
}  // namespace ringcal
