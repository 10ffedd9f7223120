// Limits on what an input may claim that more than one reader checks: a scan's layers, an image's
// side. One value each, so a scan the simulator writes, the PCD reader reads, the manifest
// describes and a parameter refers to share one bound.
#pragma once

namespace ringcal {

// Layers of a spinning lidar, and the layer (ring) index a scan's points may carry: the densest
// lidar sold has 128; 1024 leaves room and bounds the per-layer loops and tables of the detectors
// and the simulator (scans store the index in 16 bits).
constexpr int kMaxLidarLayers = 1024;

// px: the widest or tallest image ringcal reads, and the largest pixel coordinate a region or a
// lens file's resolution may name. No camera image is a hundred thousand pixels on a side; the
// bound also keeps the int casts of coordinates read as doubles safe.
constexpr int kMaxImageSidePx = 100000;

// Poses a dataset may hold (a manifest's list, a folder's pairs, a simulated dataset): a
// calibration takes six to some tens; a thousand is a folder of a recording's frames paired by
// mistake, and each pose costs its detection's time and memory.
constexpr int kMaxPoses = 1000;

}  // namespace ringcal
