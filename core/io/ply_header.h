// A PLY file's header read before PCL's reader sees it. PCL allocates every element's records
// from the counts its header claims ("element vertex 4294967290" costs it 48 GB) before reading
// a byte of the body, so the counts are bounded here by what the body can hold.
#pragma once

#include <filesystem>
#include <string>

namespace ringcal {

// "" when the header is whole (ply, format, elements and their properties, end_header in the
// first megabyte) and every element's records fit in the bytes after it: a binary record takes
// its properties' bytes at least (a list its count), an ASCII one two bytes a property (a digit
// and a separator). Otherwise the reason, for a message that names the file.
std::string CheckPlyClaim(const std::filesystem::path& path);

}  // namespace ringcal
