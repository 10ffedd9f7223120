#include "common/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

namespace ringcal {

namespace fs = std::filesystem;

std::string FileError(const fs::path& path, const std::string& reason) {
  return "'" + path.string() + "': " + reason;
}

std::string LowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Status CheckRegularFile(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return Status::Error(FileError(path, "file does not exist"));
  if (fs::is_directory(status)) return Status::Error(FileError(path, "is a folder, not a file"));
  if (!fs::is_regular_file(status))
    return Status::Error(FileError(
        path, "is not a regular file (a pipe, a device or a socket): ringcal reads only files"));
  return Status::Ok();
}

StatusOr<std::string> ReadFileBytes(const fs::path& path) {
  if (Status regular = CheckRegularFile(path); !regular.ok()) return regular;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(FileError(path, "cannot be opened for reading"));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Status::Error(FileError(path, "read error"));
  return bytes;
}

Status WriteFileAtomically(const fs::path& path, const std::string& content) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Status::Error(FileError(path, "its folder '" + dir.string() + "' does not exist"));
  // Only a regular file is replaced: renamed over, a device node (as root, /dev/null), a pipe or
  // a folder would be replaced by the file.
  const fs::file_status existing = fs::status(path, ec);
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    return Status::Error(FileError(
        path, "is not a regular file (a folder, a device, a pipe or a socket): not replaced"));

  std::random_device rd;
  const fs::path tmp =
      dir / ("." + path.filename().string() + ".tmp-" + std::to_string(rd() % 1000000));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    return Status::Error(
        FileError(path, std::string("cannot be written: ") + std::strerror(errno)));

  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      fs::remove(tmp, ec);
      return Status::Error(FileError(path, "write failed: " + reason));
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    fs::remove(tmp, ec);
    return Status::Error(FileError(path, "write failed: " + reason));
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();  // before remove() overwrites ec
    fs::remove(tmp, ec);
    return Status::Error(FileError(path, "cannot replace the file: " + reason));
  }
  return Status::Ok();
}

Status CheckOutputs(const std::vector<fs::path>& outputs, const std::vector<fs::path>& inputs) {
  auto key = [](const fs::path& p) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::absolute(p, ec).lexically_normal() : canonical;
  };
  std::vector<fs::path> input_keys;
  for (const fs::path& p : inputs) input_keys.push_back(key(p));
  std::vector<fs::path> seen;
  for (const fs::path& out : outputs) {
    const fs::path k = key(out);
    for (const fs::path& in : input_keys)
      if (k == in) return Status::Error(FileError(out, "is an input of this run; not overwritten"));
    for (const fs::path& other : seen)
      if (k == other) return Status::Error(FileError(out, "is named for two outputs of this run"));
    seen.push_back(k);
  }
  return Status::Ok();
}

Status CheckNewFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) &&
      !(std::filesystem::is_directory(dir, ec) && std::filesystem::is_empty(dir, ec)))
    return Status::Error(FileError(dir, "exists and is not an empty folder; not overwritten"));
  const std::filesystem::path parent =
      dir.has_parent_path() ? dir.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    return Status::Error(FileError(dir, "its folder '" + parent.string() + "' does not exist"));
  return Status::Ok();
}

StagedFolder::StagedFolder(std::filesystem::path dir) : dir_(std::move(dir)) {
  status_ = CheckNewFolder(dir_);
  if (!status_) return;
  const std::filesystem::path parent =
      dir_.has_parent_path() ? dir_.parent_path() : std::filesystem::path(".");
  staging_ = parent / ("." + dir_.filename().string() + ".tmp");
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);  // left by a run that was killed
  std::filesystem::create_directories(staging_, ec);
  if (ec) status_ = Status::Error(FileError(staging_, "cannot create the folder: " + ec.message()));
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) std::filesystem::remove_all(staging_, ec);
}

Status StagedFolder::Commit() {
  if (!status_) return status_;
  std::error_code ec;
  if (std::filesystem::exists(dir_, ec)) std::filesystem::remove(dir_, ec);  // the empty one
  std::filesystem::rename(staging_, dir_, ec);
  if (ec) return Status::Error(FileError(dir_, "cannot create the folder: " + ec.message()));
  committed_ = true;
  return Status::Ok();
}

}  // namespace ringcal
