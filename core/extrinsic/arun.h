// The closed-form initial guess (paper III-C.1, eqs. 15-18): Arun, Huang and Blostein's SVD of the
// correlation of the centred circle centres, the reflection case handled, and the circles'
// normals as extra direction correspondences.
#pragma once

#include <vector>

#include "common/status.h"
#include "extrinsic/pose_pair.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

struct ArunOptions {
  // Weight of the normals against the centres. All target centres of a 4-layer lidar lie close to
  // one plane at the lidar's height; the centres then leave the tilt about the lidar's horizontal
  // axes weakly determined, and the normals pin it. 0 = centres only (the paper's eqs. 15-18).
  double normal_weight = 1.0;
  bool Check(std::string* why) const;
};

// T_camera_lidar with camera centre ~ R * lidar centre + t. Needs 3 poses at least (2 with
// normals); fails on fewer.
StatusOr<Rigid3> ArunInitialGuess(const std::vector<PosePair>& poses,
                                  const ArunOptions& options = {});

}  // namespace ringcal::extrinsic
