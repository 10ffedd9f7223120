#include "lidar/beams.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ringcal::lidar {

Eigen::Vector3d BeamDirection(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

std::vector<Beam> ToBeams(const Scan& scan, int scan_index, const LayerOptions& options,
                          std::string* note) {
  std::vector<Beam> beams;
  AppendBeams(scan, scan_index, options, note, nullptr, &beams);
  return beams;
}

void AppendBeams(const Scan& scan, int scan_index, const LayerOptions& options, std::string* note,
                 const std::function<bool(const Eigen::Vector3d&)>& keep, std::vector<Beam>* out) {
  const size_t first = out->size();
  out->reserve(first + scan.points.size());
  for (const ScanPoint& q : scan.points) {
    Beam b;
    b.point = Eigen::Vector3d(q.x, q.y, q.z);
    b.range = b.point.norm();
    if (b.range < 1e-6 || (keep && !keep(b.point))) continue;
    b.azimuth = std::atan2(b.point.y(), b.point.x());
    b.elevation = std::asin(std::clamp(b.point.z() / b.range, -1.0, 1.0));
    b.layer = scan.has_layer ? q.layer : -1;
    b.scan = scan_index;
    if (scan.has_intensity) b.intensity = q.intensity;
    out->push_back(b);
  }
  if (scan.has_layer || out->size() == first) return;
  Beam* beams = out->data() + first;
  const size_t count = out->size() - first;

  // Layers from elevation: sort, split where the elevation jumps.
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return beams[a].elevation < beams[b].elevation; });
  const double gap = options.elevation_gap_deg * M_PI / 180.0;
  int layer = 0;
  double layer_start = beams[order[0]].elevation, widest = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    const double e = beams[order[k]].elevation;
    if (k > 0 && e - beams[order[k - 1]].elevation > gap) ++layer, layer_start = e;
    widest = std::max(widest, e - layer_start);
    beams[order[k]].layer = layer;
  }
  if (widest > kMaxLayerSpanDeg * M_PI / 180.0) {
    // One "layer" spread over degrees: the elevations are continuous (a non-repetitive lidar).
    for (size_t k = 0; k < count; ++k) beams[k].layer = -1;
    if (note)
      *note = "the elevations form no layers (one run of them spans " +
              std::to_string(static_cast<int>(std::lround(widest * 180 / M_PI))) + " deg)";
    return;
  }
  if (note && layer + 1 > kMaxLayers)
    *note = "found " + std::to_string(layer + 1) +
            " elevation clusters: the scan may not come from a multi-layer lidar";
}

std::vector<std::vector<const Beam*>> LayersByAzimuth(const std::vector<Beam>& beams, int scan) {
  int layers = 0;
  for (const Beam& b : beams) layers = std::max(layers, b.layer + 1);
  std::vector<std::vector<const Beam*>> out(static_cast<size_t>(layers));
  for (const Beam& b : beams)
    if (b.scan == scan && b.layer >= 0) out[static_cast<size_t>(b.layer)].push_back(&b);
  // A spinning lidar's driver writes each layer in firing order, mostly sorted already.
  const auto by_azimuth = [](const Beam* a, const Beam* b) { return a->azimuth < b->azimuth; };
  for (auto& layer : out)
    if (!std::is_sorted(layer.begin(), layer.end(), by_azimuth))
      std::sort(layer.begin(), layer.end(), by_azimuth);
  return out;
}

// rad: neighbours along a layer closer in azimuth than this are one beam's returns (a dual-return
// lidar's, or a scan's duplicate), not a step.
constexpr double kSameAzimuthRad = 1e-7;

double EstimateAzimuthStep(const std::vector<std::vector<const Beam*>>& layers) {
  std::vector<double> steps;
  for (const auto& layer : layers)
    for (size_t i = 1; i < layer.size(); ++i) {
      const double d = layer[i]->azimuth - layer[i - 1]->azimuth;
      if (d > kSameAzimuthRad) steps.push_back(d);
    }
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

}  // namespace ringcal::lidar
