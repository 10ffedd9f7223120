// The paper's reference (V.A, [18]): PCL's IterativeClosestPoint between the same point sets the
// refinement uses (m points on every pose's lidar and camera circle), from Arun's guess.
#pragma once

#include <vector>

#include "common/status.h"
#include "extrinsic/pose_pair.h"
#include "geometry/rigid3.h"

namespace ringcal::extrinsic {

// points_per_circle: the camera circle's samples the lidar's are matched to (the solve passes its
// RefineOptions' m).
StatusOr<Rigid3> IcpReference(const std::vector<PosePair>& poses, const Rigid3& initial,
                              int points_per_circle);

}  // namespace ringcal::extrinsic
