// A lidar scan as ringcal holds it: finite points in the lidar frame with their intensity and
// layer where the file has them. Reading and writing scans is io/scan_io.h's.
#pragma once

#include <cstddef>
#include <vector>

namespace ringcal {

struct ScanPoint {
  float x = 0, y = 0, z = 0;  // metres, lidar frame
  float intensity = 0;
  int layer = -1;  // scan layer (ring) index; -1 when the file has no layer field
};

struct Scan {
  std::vector<ScanPoint> points;  // finite points only
  bool has_intensity = false;
  bool has_layer = false;
  size_t skipped_nan = 0;  // points with a NaN coordinate (no return), dropped
};

}  // namespace ringcal
