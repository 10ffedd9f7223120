#include "lidar/lidar_spot.h"

namespace ringcal::lidar {

SpotEvidence MeasureSpot(const std::vector<const LidarDetection*>& poses, double radius) {
  SpotEvidence e;
  double weights = 0, sum = 0;
  for (const LidarDetection* d : poses) {
    const double range = d->centre.norm();
    if (!d->usable || !(range > 0) || !std::isfinite(d->free_radius_sigma) ||
        !(d->free_radius_sigma > 0))
      continue;
    const double sigma = d->free_radius_sigma / range;
    const double w = 1 / (sigma * sigma);
    sum += w * (radius - d->free_radius) / range;
    weights += w;
    ++e.poses;
  }
  if (e.poses == 0) return e;
  e.half_angle = sum / weights;
  e.sigma = 1 / std::sqrt(weights);
  return e;
}

SpotEvidence FitForLidarSpot(const std::vector<LidarDetection*>& poses, double radius) {
  const SpotEvidence e =
      MeasureSpot(std::vector<const LidarDetection*>(poses.begin(), poses.end()), radius);
  for (LidarDetection* d : poses)
    if (d->usable) RefitLidarCircle(d, e.Shows());
  return e;
}

}  // namespace ringcal::lidar
