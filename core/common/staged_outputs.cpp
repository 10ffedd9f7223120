#include "common/staged_outputs.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>

#include "common/files.h"

namespace ringcal {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTemporaryMark = ".tmp-";

fs::path FolderOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

// The process id in a TemporarySibling name (".NAME.tmp-PID-N"), 0 when it is not one.
pid_t TemporaryOwner(const std::string& name) {
  if (name.empty() || name[0] != '.') return 0;
  const size_t mark = name.rfind(kTemporaryMark);
  if (mark == std::string::npos) return 0;
  const std::string tail = name.substr(mark + std::strlen(kTemporaryMark));
  const size_t dash = tail.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == tail.size() || dash > 9) return 0;
  auto digits = [](const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  };
  if (!digits(tail.substr(0, dash)) || !digits(tail.substr(dash + 1))) return 0;
  return static_cast<pid_t>(std::stol(tail.substr(0, dash)));
}

bool Runs(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

Status WriteAll(const fs::path& target, const fs::path& temporary, const std::string& content) {
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    return Status::Error(
        StatusCode::kWriteFailed,
        FileError(target, std::string("cannot be written: ") + std::strerror(errno)));
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      return Status::Error(StatusCode::kWriteFailed, FileError(target, "write failed: " + reason));
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    return Status::Error(StatusCode::kWriteFailed, FileError(target, "write failed: " + reason));
  }
  if (::close(fd) != 0)
    return Status::Error(StatusCode::kWriteFailed,
                         FileError(target, std::string("write failed: ") + std::strerror(errno)));
  return Status::Ok();
}

}  // namespace

Status CheckWritable(const fs::path& path) {
  std::error_code ec;
  const fs::path dir = FolderOf(path);
  if (!fs::is_directory(dir, ec))
    return Status::Error(StatusCode::kNotFound,
                         FileError(path, "its folder '" + dir.string() + "' does not exist"));
  const fs::file_status existing = fs::status(path, ec);
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    return Status::Error(
        StatusCode::kNotAFile,
        FileError(path,
                  "is not a regular file (a folder, a device, a pipe or a socket): not replaced"));
  return Status::Ok();
}

fs::path TemporarySibling(const fs::path& path) {
  static thread_local std::mt19937 rng{std::random_device{}()};
  return FolderOf(path) / ("." + path.filename().string() + kTemporaryMark +
                           std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000000));
}

void RemoveStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t owner = TemporaryOwner(it->path().filename().string());
    if (owner <= 0 || owner == ::getpid() || Runs(owner)) continue;
    std::error_code rm;
    if (it->is_symlink(rm)) continue;  // never ours
    fs::remove_all(it->path(), rm);
  }
}

StagedFiles::~StagedFiles() {
  if (committed_) return;
  std::error_code ec;
  for (const Entry& e : staged_) fs::remove(e.temporary, ec);
  for (auto it = made_folders_.rbegin(); it != made_folders_.rend(); ++it)
    if (fs::is_empty(*it, ec)) fs::remove(*it, ec);
}

Status StagedFiles::MakeFolder(const fs::path& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return Status::Ok();
  if (fs::exists(fs::symlink_status(dir, ec)))
    return Status::Error(StatusCode::kNotAFile, FileError(dir, "exists and is not a folder"));
  if (!fs::is_directory(FolderOf(dir), ec))
    return Status::Error(
        StatusCode::kNotFound,
        FileError(dir, "its folder '" + FolderOf(dir).string() + "' does not exist"));
  if (!fs::create_directory(dir, ec) || ec)
    return Status::Error(StatusCode::kWriteFailed,
                         FileError(dir, "cannot create the folder: " + ec.message()));
  made_folders_.push_back(dir);
  return Status::Ok();
}

Status StagedFiles::AddWritten(const fs::path& path,
                               const std::function<Status(const fs::path&)>& write) {
  if (Status s = CheckWritable(path); !s.ok()) return s;
  const fs::path dir = FolderOf(path);
  if (std::find(cleaned_.begin(), cleaned_.end(), dir) == cleaned_.end()) {
    RemoveStaleTemporaries(dir);
    cleaned_.push_back(dir);
  }
  const fs::path temporary = TemporarySibling(path);
  staged_.push_back({path, temporary});  // removed by the destructor whatever write() leaves
  return write(temporary);
}

Status StagedFiles::Add(const fs::path& path, const std::string& content) {
  return AddWritten(path,
                    [&](const fs::path& temporary) { return WriteAll(path, temporary, content); });
}

Status StagedFiles::Commit() {
  for (size_t i = 0; i < staged_.size(); ++i) {
    const Entry& e = staged_[i];
    // Checked again: the run may have taken minutes, and the rename would replace a node.
    Status s = CheckWritable(e.path);
    if (s.ok() && ::rename(e.temporary.c_str(), e.path.c_str()) != 0)
      s = Status::Error(
          StatusCode::kWriteFailed,
          FileError(e.path, std::string("cannot replace the file: ") + std::strerror(errno)));
    if (!s.ok()) {
      // What is renamed is whole and stays; the rest is removed by the destructor.
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
      return s;
    }
  }
  committed_ = true;
  return Status::Ok();
}

Status CheckNewFolder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)) &&
      !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    return Status::Error(StatusCode::kWouldOverwrite,
                         FileError(dir, "exists and is not an empty folder; not overwritten"));
  if (!fs::is_directory(FolderOf(dir), ec))
    return Status::Error(
        StatusCode::kNotFound,
        FileError(dir, "its folder '" + FolderOf(dir).string() + "' does not exist"));
  return Status::Ok();
}

StagedFolder::StagedFolder(fs::path dir) : dir_(std::move(dir)) {
  if (!dir_.has_filename()) dir_ = dir_.parent_path();  // "out/" names the folder "out"
  status_ = CheckNewFolder(dir_);
  if (!status_) return;
  RemoveStaleTemporaries(FolderOf(dir_));
  const fs::path staging = TemporarySibling(dir_);
  std::error_code ec;
  // create_directory fails on anything already there: a staging folder is only ever our own.
  if (!fs::create_directory(staging, ec) || ec) {
    status_ = Status::Error(StatusCode::kWriteFailed,
                            FileError(dir_, "cannot create the folder beside it: " +
                                                (ec ? ec.message() : "the name is taken")));
    return;
  }
  staging_ = staging;
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
}

Status StagedFolder::Unstaged(const Status& s) const {
  if (s.ok() || staging_.empty()) return s;
  std::string message = s.message();
  const std::string from = staging_.string(), to = dir_.string();
  for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at))
    message.replace(at, from.size(), to), at += to.size();
  return Status::Error(s.code(), message);
}

Status StagedFolder::Commit() {
  if (!status_) return status_;
  std::error_code ec;
  if (fs::is_directory(dir_, ec)) fs::remove(dir_, ec);  // the empty one CheckNewFolder allowed
  fs::rename(staging_, dir_, ec);
  if (ec)
    return Status::Error(StatusCode::kWriteFailed,
                         FileError(dir_, "cannot create the folder: " + ec.message()));
  committed_ = true;
  return Status::Ok();
}

}  // namespace ringcal
