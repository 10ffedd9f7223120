// Small file helpers shared by the readers and writers of core/io.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/status.h"

namespace ringcal {

// Bytes: the largest file ringcal reads. A pose's largest, a cloud of some 150 accumulated sweeps
// of a 128-layer lidar, is under it; a reader holds a file two or three times over while it
// converts it, so a larger one would take memory a laptop does not have.
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{2} << 30;

// Whether `path` is a file ringcal may read: it exists, is a regular file (after symbolic links)
// and is at most kMaxInputFileBytes. A pipe, a device or a socket would block a reader forever or
// never end: refused, the message naming the file.
Status CheckRegularFile(const std::filesystem::path& path);

// The whole file as bytes (a regular file: CheckRegularFile), or an error naming the file ("does
// not exist", "is a folder", ...).
StatusOr<std::string> ReadFileBytes(const std::filesystem::path& path);

// At most the first `max_bytes` of the file ("" when it cannot be read): for headers, so that a
// header line as long as the file is never read whole.
std::string ReadFileHead(const std::filesystem::path& path, size_t max_bytes);

// Writes `content` to `path` so that a reader sees either the old file or the whole new one: one
// StagedFiles (common/staged_outputs.h) of one file. On any failure `path` is left as it was.
// Only a regular file (or no file) at `path` is replaced.
Status WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

// Whether a run may write `outputs`: none of them may be one of its `inputs` or another output
// (compared as absolute, normalised paths, through symbolic links). The message names the file.
Status CheckOutputs(const std::vector<std::filesystem::path>& outputs,
                    const std::vector<std::filesystem::path>& inputs);

// "'<path>': <reason>", the shape of every file error message.
std::string FileError(const std::filesystem::path& path, const std::string& reason);

// Lower-case extension with its dot (".pcd"), "" when there is none.
std::string LowerExtension(const std::filesystem::path& path);

}  // namespace ringcal
