// The rig a benchmark simulates, from the environment:
//   RINGCAL_BENCH_LIDAR=NAME  a lidar of sim/lidar_presets.h (default: the rig's, the paper's)
//   RINGCAL_BENCH_MOUNT=M     the lidar's height over the ground, m (default the rig's 0.5 m)
//   RINGCAL_BENCH_LENS=LENS   fisheye: SimulationOptions::FisheyeCamera (1280x800, fx 820, the
//                             real recording's k1..k4, corners 60 deg off the axis);
//                             fisheye-wide: 1280x800 equidistant, fx 400, 190 deg field of view,
//                             targets up to 80 deg to the side.
//                             Either on a roof rig, the camera 0.3 m under the lidar, so that
//                             targets up to 60 deg to the side are as far off the camera's axis.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/lidar_presets.h"
#include "sim/simulation_options.h"

namespace ringcal::bench {

// The roof rig the fisheye is benchmarked on: the camera 0.3 m under the lidar, so that targets
// up to 60 deg to the side are as far off the camera's axis.
inline void UseFisheyeRoofRig(sim::SimulationOptions* o) {
  o->camera = sim::SimulationOptions::FisheyeCamera();
  o->T_camera_lidar = sim::ExtrinsicFromAngles(2.0, 0.4, -0.3, Eigen::Vector3d(0.05, -0.3, 0.1));
}

// False (with a message) on an unknown name.
inline bool ApplyRigOverrides(sim::SimulationOptions* o) {
  if (const char* lidar = std::getenv("RINGCAL_BENCH_LIDAR")) {
    auto model = sim::LidarPreset(lidar);
    if (!model) return std::fprintf(stderr, "%s\n", model.message().c_str()), false;
    o->lidar = *model;
  }
  if (const char* mount = std::getenv("RINGCAL_BENCH_MOUNT")) o->ground_height = std::atof(mount);
  if (const char* lens = std::getenv("RINGCAL_BENCH_LENS")) {
    const std::string name = lens;
    if (name == "pinhole") return true;
    if (name != "fisheye" && name != "fisheye-wide")
      return std::fprintf(stderr, "RINGCAL_BENCH_LENS: pinhole, fisheye or fisheye-wide\n"), false;
    UseFisheyeRoofRig(o);
    if (name == "fisheye-wide") {
      o->camera.fx = o->camera.fy = 400;
      o->camera.distortion = {0, 0, 0, 0};
      o->render.field_of_view_deg = 190;
      o->target_azimuth_max_deg = 80;
    }
  }
  return true;
}

}  // namespace ringcal::bench
