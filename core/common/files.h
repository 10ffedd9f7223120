// Small file helpers shared by the readers and writers of core/io.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/status.h"

namespace ringcal {

// Whether `path` is a file ringcal may read: it exists and is a regular file (after symbolic
// links). A pipe, a device or a socket would block a reader forever or never end: refused, the
// message naming the file.
Status CheckRegularFile(const std::filesystem::path& path);

// The whole file as bytes (a regular file: CheckRegularFile), or an error naming the file ("does
// not exist", "is a folder", ...).
StatusOr<std::string> ReadFileBytes(const std::filesystem::path& path);

// Writes `content` to `path` so that a reader sees either the old file or the whole new one: the
// bytes go to a temporary file in the same folder, are flushed, then renamed over `path`. On any
// failure the temporary file is removed and `path` is left as it was. Only a regular file (or no
// file) at `path` is replaced.
Status WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

// Whether a run may write `outputs`: none of them may be one of its `inputs` or another output
// (compared as absolute, normalised paths, through symbolic links). The message names the file.
Status CheckOutputs(const std::vector<std::filesystem::path>& outputs,
                    const std::vector<std::filesystem::path>& inputs);

// Whether `dir` can become a new output folder: it must not exist, or be an empty folder, and its
// parent must exist. The message names the folder.
Status CheckNewFolder(const std::filesystem::path& dir);

// A new output folder written whole or not at all: the constructor checks `dir` (CheckNewFolder)
// and makes a hidden staging folder beside it, the caller writes into path(), and Commit() renames
// it to `dir`. Destroyed without a successful Commit(), the staging folder is removed.
class StagedFolder {
 public:
  explicit StagedFolder(std::filesystem::path dir);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const Status& status() const { return status_; }  // why the folder cannot be made
  const std::filesystem::path& path() const { return staging_; }
  Status Commit();

 private:
  std::filesystem::path dir_, staging_;
  Status status_;
  bool committed_ = false;
};

// "'<path>': <reason>", the shape of every file error message.
std::string FileError(const std::filesystem::path& path, const std::string& reason);

// Lower-case extension with its dot (".pcd"), "" when there is none.
std::string LowerExtension(const std::filesystem::path& path);

}  // namespace ringcal
