// Lidar returns as beams: each point with its range, azimuth, elevation, layer and scan, the form
// the hole-border search works on.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "domain/scan.h"

namespace ringcal::lidar {

struct Beam {
  Eigen::Vector3d point;  // lidar frame, m
  double range = 0;       // m
  double azimuth = 0;     // rad, atan2(y, x)
  double elevation = 0;   // rad
  int layer = -1;
  int scan = 0;  // index of the scan among the pose's scans
  // The return's intensity as the scan has it; NaN when the scan has none.
  float intensity = std::numeric_limits<float>::quiet_NaN();
};

// Unit direction of a beam at (azimuth, elevation).
Eigen::Vector3d BeamDirection(double azimuth, double elevation);

// The most layers of any spinning lidar (Ouster OS1-128, Hesai Pandar128): a scan without a
// layer field whose elevations fall into more clusters than this has no layers (a
// non-repetitive lidar).
constexpr int kMaxLayers = 128;

// deg: the elevations of one layer of a spinning lidar agree to a few hundredths of a degree
// (more only close by, where the lasers' offsets from the axis show); a run of elevations without
// a gap that spans more than this is no layer.
constexpr double kMaxLayerSpanDeg = 1.0;

struct LayerOptions {
  // Without a layer field, points whose elevations differ by more than this start a new layer.
  // Beams of one layer share one elevation; adjacent layers of a multi-layer lidar are 0.8 deg
  // apart (some 0.1 deg at the least).
  double elevation_gap_deg = 0.05;
};

// Beams of one scan. When the scan has no layer field, layers are found from the elevation angle
// (clusters of equal elevation, numbered from the lowest); *note explains a clustering that does
// not look like a multi-layer lidar (left untouched otherwise). Elevations that form no layers
// (a run of them wider than kMaxLayerSpanDeg) leave every beam's layer at -1.
std::vector<Beam> ToBeams(const Scan& scan, int scan_index, const LayerOptions& options = {},
                          std::string* note = nullptr);
// The same beams appended to *out, only those whose point `keep` accepts (all when it is empty);
// the layers are found from this scan's beams alone. A 128-layer sweep is 260,000 beams: they are
// made in place, never copied.
void AppendBeams(const Scan& scan, int scan_index, const LayerOptions& options, std::string* note,
                 const std::function<bool(const Eigen::Vector3d&)>& keep, std::vector<Beam>* out);

// Beams of each layer of one scan, in increasing azimuth: result[layer] (empty layers kept).
std::vector<std::vector<const Beam*>> LayersByAzimuth(const std::vector<Beam>& beams, int scan);

// Median azimuth step between neighbouring beams of the layers (rad), 0 when unknown.
double EstimateAzimuthStep(const std::vector<std::vector<const Beam*>>& layers);

}  // namespace ringcal::lidar
