// Verdicts of the camera's detection that the workbench tells apart from a failure.
#pragma once

namespace ringcal {

// A ring measured whose pose waits for the camera intrinsics (estimated from every pose's rings
// once all are measured): not a failure, a step not taken yet (a detection cancelled before the
// estimate leaves its poses so).
inline constexpr const char* kRingWaitsForIntrinsics =
    "ring found, its pose waits for the camera intrinsics";

}  // namespace ringcal
