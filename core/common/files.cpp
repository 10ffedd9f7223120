#include "common/files.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

#include "common/staged_outputs.h"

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
  // Other than "not there" (the path or a folder on its way): a folder on the way that may not be
  // searched, a loop of links.
  const bool absent =
      ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
  if (ec && !absent)
    return Status::Error(StatusCode::kUnreadable,
                         FileError(path, "cannot be looked at: " + ec.message()));
  if (!fs::exists(status))
    return Status::Error(StatusCode::kNotFound, FileError(path, "file does not exist"));
  if (fs::is_directory(status))
    return Status::Error(StatusCode::kNotAFile, FileError(path, "is a folder, not a file"));
  if (!fs::is_regular_file(status))
    return Status::Error(
        StatusCode::kNotAFile,
        FileError(
            path,
            "is not a regular file (a pipe, a device or a socket): ringcal reads only files"));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes)
    return Status::Error(
        StatusCode::kTooLarge,
        FileError(path, "is " + std::to_string(size >> 20) + " MiB, larger than the " +
                            std::to_string(kMaxInputFileBytes >> 20) + " MiB ringcal reads"));
  return Status::Ok();
}

StatusOr<std::string> ReadFileBytes(const fs::path& path) {
  if (Status regular = CheckRegularFile(path); !regular.ok()) return regular;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Status::Error(StatusCode::kUnreadable, FileError(path, "cannot be opened for reading"));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Status::Error(StatusCode::kUnreadable, FileError(path, "read error"));
  return bytes;
}

std::string ReadFileHead(const fs::path& path, size_t max_bytes) {
  std::string head(max_bytes, '\0');
  std::ifstream file(path, std::ios::binary);
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(file.gcount()));
  return head;
}

Status WriteFileAtomically(const fs::path& path, const std::string& content) {
  StagedFiles file;
  if (Status s = file.Add(path, content); !s.ok()) return s;
  return file.Commit();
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
      if (k == in)
        return Status::Error(StatusCode::kWouldOverwrite,
                             FileError(out, "is an input of this run; not overwritten"));
    for (const fs::path& other : seen)
      if (k == other)
        return Status::Error(StatusCode::kWouldOverwrite,
                             FileError(out, "is named for two outputs of this run"));
    seen.push_back(k);
  }
  return Status::Ok();
}

}  // namespace ringcal
