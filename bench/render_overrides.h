// The renderer settings a camera benchmark takes from the environment, for experiments:
// NOISE (grey levels), BLUR (pixels, Gaussian sigma) and SS (rays per pixel along each axis).
#pragma once

#include <cstdlib>

#include "sim/camera_sim.h"

namespace ringcal::bench {

inline void ApplyRenderOverrides(sim::CameraRenderOptions* r) {
  if (const char* v = std::getenv("NOISE")) r->noise_levels = std::atof(v);
  if (const char* v = std::getenv("BLUR")) r->blur_sigma_px = std::atof(v);
  if (const char* v = std::getenv("SS")) r->supersampling = std::atoi(v);
}

}  // namespace ringcal::bench
