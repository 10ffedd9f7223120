// Scan reading by extension; KITTI .bin here, PCD and PLY in scan_pcd.cpp.
#include "io/scan_io.h"

#include <cmath>
#include <cstring>

#include "common/files.h"

namespace ringcal {

StatusOr<Scan> ReadPclScan(const std::filesystem::path& path, bool ply);  // scan_pcd.cpp

const std::vector<std::string>& LayerFieldNames() {
  static const std::vector<std::string> names = {"ring", "layer", "laser_id", "channel"};
  return names;
}

namespace {

StatusOr<Scan> ReadKittiBin(const std::filesystem::path& path) {
  auto bytes = ReadFileBytes(path);
  if (!bytes) return bytes.status();
  constexpr size_t kRecord = 4 * sizeof(float);
  if (bytes->empty())
    return Status::Error(StatusCode::kBadValue, FileError(path, "the scan is empty (0 points)"));
  if (bytes->size() % kRecord != 0)
    return Status::Error(
        StatusCode::kMalformed,
        FileError(
            path,
            "size " + std::to_string(bytes->size()) +
                " bytes is not a multiple of 16: not a KITTI scan (float32 x y z reflectance), "
                "or truncated"));
  Scan scan;
  scan.has_intensity = true;
  const size_t n = bytes->size() / kRecord;
  scan.points.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    float v[4];
    std::memcpy(v, bytes->data() + i * kRecord, kRecord);
    if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2])) {
      ++scan.skipped_nan;
      continue;
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      return Status::Error(
          StatusCode::kBadValue,
          FileError(path, "point " + std::to_string(i) + " has an infinite coordinate"));
    for (int k = 0; k < 3; ++k)
      if (std::abs(v[k]) > kMaxScanCoordinateM)
        return Status::Error(
            StatusCode::kBadValue,
            FileError(path, "point " + std::to_string(i) + " has a coordinate of " +
                                std::to_string(v[k]) + " m, beyond any lidar's range"));
    ScanPoint p;
    p.x = v[0];
    p.y = v[1];
    p.z = v[2];
    p.intensity = std::isfinite(v[3]) ? v[3] : 0.0f;
    scan.points.push_back(p);
  }
  if (scan.points.empty())
    return Status::Error(StatusCode::kBadValue,
                         FileError(path, "no finite point in the scan (all NaN)"));
  return scan;
}

}  // namespace

StatusOr<Scan> ReadScan(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".pcd") return ReadPclScan(path, false);
  if (ext == ".ply") return ReadPclScan(path, true);
  if (ext == ".bin") return ReadKittiBin(path);
  return Status::Error(
      StatusCode::kUnsupported,
      FileError(path, "unknown scan format '" + ext + "' (ringcal reads .pcd, .ply and .bin)"));
}

}  // namespace ringcal
