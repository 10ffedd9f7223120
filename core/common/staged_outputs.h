// Outputs written whole or not at all. A run's files are first written beside their final names
// as hidden temporaries (".NAME.tmp-PID-N"), then renamed over them together once every one is
// whole, so a failure or a kill midway leaves the user's files as they were. Temporaries a killed
// run left behind are removed by the next run that writes into the same folder.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/status.h"

namespace ringcal {

// Whether `path` may be written by a run: its folder exists, and what is there now, if anything,
// is a regular file (renamed over, a device node, a pipe or a folder would be replaced by it).
// Checked before the run's work, so a run does not solve for minutes and then refuse.
Status CheckWritable(const std::filesystem::path& path);

// The hidden temporary a write of `path` goes through: same folder, ".NAME.tmp-PID-N".
std::filesystem::path TemporarySibling(const std::filesystem::path& path);

// Removes from `dir` the temporaries (files or staging folders) named by TemporarySibling for a
// process that no longer runs. Anything else, and a live run's temporaries, is left alone.
void RemoveStaleTemporaries(const std::filesystem::path& dir);

// A set of files committed together. Add() writes each one whole to its temporary; Commit()
// renames them all over their paths; destroyed without a Commit(), every temporary is removed,
// and the folders MakeFolder() created too.
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  // Creates `dir` if it is missing (not its parents); removed again if nothing is committed.
  Status MakeFolder(const std::filesystem::path& dir);
  Status Add(const std::filesystem::path& path, const std::string& content);
  // For writers that only write files (PCL's): `write` writes the temporary path it is given.
  Status AddWritten(const std::filesystem::path& path,
                    const std::function<Status(const std::filesystem::path&)>& write);
  Status Commit();

 private:
  struct Entry {
    std::filesystem::path path, temporary;
  };
  std::vector<Entry> staged_;
  std::vector<std::filesystem::path> made_folders_, cleaned_;
  bool committed_ = false;
};

// Whether `dir` can become a new output folder: it must not exist, or be an empty folder, and its
// parent must exist. The message names the folder.
Status CheckNewFolder(const std::filesystem::path& dir);

// A new output folder written whole or not at all: the constructor checks `dir` (CheckNewFolder)
// and makes a hidden staging folder of its own beside it (TemporarySibling: two runs never share
// one), the caller writes into path(), and Commit() renames it to `dir`. Destroyed without a
// successful Commit(), the staging folder is removed.
class StagedFolder {
 public:
  explicit StagedFolder(std::filesystem::path dir);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const Status& status() const { return status_; }  // why the folder cannot be made
  const std::filesystem::path& path() const { return staging_; }
  // `s` with the staging folder's name replaced by the folder's own, for the user's messages.
  Status Unstaged(const Status& s) const;
  Status Commit();

 private:
  std::filesystem::path dir_, staging_;
  Status status_;
  bool committed_ = false;
};

}  // namespace ringcal
