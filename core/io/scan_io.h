// Lidar scans: PCD v0.7 (ascii, binary, binary_compressed) through PCL's reader, KITTI .bin
// (float32 x y z reflectance) and PLY. PCL types stay inside the .cpp files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/status.h"
#include "domain/scan.h"

namespace ringcal {

// The largest coordinate a scan point may have, m: no lidar measures 100 km, and a float64 of
// 1e300 would become an infinite float.
inline constexpr double kMaxScanCoordinateM = 1e5;

// Layer field names accepted in PCD and PLY files, in order of preference.
const std::vector<std::string>& LayerFieldNames();

// Reads a scan by extension (.pcd, .bin, .ply). Errors name the file: missing, empty, truncated,
// point count not matching the header, no x/y/z fields, infinite coordinates, no finite point.
StatusOr<Scan> ReadScan(const std::filesystem::path& path);

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };
// Writes fields `x y z intensity ring` (ring as uint16), atomically.
Status WriteScanPcd(const Scan& scan, const std::filesystem::path& path,
                    PcdEncoding encoding = PcdEncoding::kBinary);

}  // namespace ringcal
