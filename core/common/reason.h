// Why an estimate cannot be used, or why a result is to be doubted (its warnings), as a code a
// script or a test can compare: the same reasons the verdicts and warnings give in words. The names
// (ReasonName) are what the result, session and detections files write; they are a contract and
// never change meaning. A verdict's prose stays for people; the code is for machines.
#pragma once

#include <optional>
#include <string>

namespace ringcal {

// A new code goes into the names table (reason.cpp) too, and before kTooUncertain, which stays
// the last: tests walk the codes up to it.
enum class ReasonCode {
  kUnspecified,         // no code given (a file written before codes, or a refusal not yet coded)
  kOk,                  // usable
  kNotDetected,         // not looked at yet
  kUnreadable,          // the pose's image or scan file could not be read
  kWaitsForIntrinsics,  // measurable only once the camera's intrinsics are known
  kBadIntrinsics,       // the intrinsics given cannot measure it
  kBadOptions,          // the options it was asked with are out of range
  kLensMismatch,        // measured under another lens model than the one solved with
  kUnsupported,         // a sensor's data of a kind this target's detector does not take yet
  kBadImage,            // the image is empty or of a kind the detector does not take
  kRegionEmpty,         // nothing inside the pose's region of interest
  kNoTarget,            // the target is not in view
  kSeveralTargets,      // more than one target in view: a region of interest would choose
  kOccluded,            // the target is partly hidden (or in a shadow)
  kCutByBorder,         // the target runs off the image or the sensor's field
  kTooFewLayers,        // too few lidar layers cross it
  kTooFewPoints,        // too few points on it
  kPoorFit,             // its points do not fit the target's shape
  kSizeMisfit,          // it does not have the manifest's size
  kDisagrees,           // the two sensors, or this pose and the others, disagree
  kNoCommonFeature,     // the sensors measured no feature in common
  kRejectedByOperator,  // set aside by the user
  kTooFewPoses,         // too few poses for the estimate
  kDegenerate,          // the poses leave the estimate undetermined
  kNotConverged,        // the solver did not converge
  // Warnings on a result that is presented:
  kIntrinsicsDominate,     // the estimated or refitted intrinsics hold most of its 1-sigma
  kUncertaintyIncomplete,  // its 1-sigma leaves out a part (the intrinsics' share)
  kIntrinsicsNotRefined,   // the joint refinement asked for was not used
  kIntrinsicsFileRefuted,  // the camera file was refuted (by the lidar's circles or the corners)
  kTooUncertain,           // estimated, but too uncertain to present
};

// The code's name in files: "several_targets".
const char* ReasonName(ReasonCode code);
// The code of a name; none for an unknown one.
std::optional<ReasonCode> ReasonFromName(const std::string& name);

}  // namespace ringcal
