// A PLY file's header read before PCL's reader sees it. PCL allocates every element's records
// from the counts its header claims ("element vertex 4294967290" costs it 48 GB) before reading
// a byte of the body, so the counts are bounded here by what the body can hold.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "common/status.h"

namespace ringcal {

// The bounds both point cloud readers (PLY here, PCD in scan_pcd.cpp) check a header's claims
// with. Bytes of header read before the body, comments included:
constexpr size_t kMaxCloudHeaderBytes = size_t{1} << 20;
// The fewest bytes an ASCII value takes (a digit and a separator); the last value of a body may
// end without its separator, one byte of slack.
constexpr double kMinAsciiValueBytes = 2;

// Ok when the header is whole (ply, format, elements and their properties, end_header in the
// first megabyte) and every element's records fit in the bytes after it: a binary record takes
// its properties' bytes at least (a list its count), an ASCII one two bytes a property (a digit
// and a separator). Otherwise the reason, for a message that names the file (the caller adds it).
Status CheckPlyClaim(const std::filesystem::path& path);

}  // namespace ringcal
