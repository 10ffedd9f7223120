#include "common/reason.h"

#include "common/code_names.h"

namespace ringcal {

namespace {

constexpr CodeName<ReasonCode> kNames[] = {
    {ReasonCode::kUnspecified, "unspecified"},
    {ReasonCode::kOk, "ok"},
    {ReasonCode::kNotDetected, "not_detected"},
    {ReasonCode::kUnreadable, "unreadable"},
    {ReasonCode::kWaitsForIntrinsics, "waits_for_intrinsics"},
    {ReasonCode::kBadIntrinsics, "bad_intrinsics"},
    {ReasonCode::kBadOptions, "bad_options"},
    {ReasonCode::kLensMismatch, "lens_mismatch"},
    {ReasonCode::kUnsupported, "unsupported"},
    {ReasonCode::kBadImage, "bad_image"},
    {ReasonCode::kRegionEmpty, "region_empty"},
    {ReasonCode::kNoTarget, "no_target"},
    {ReasonCode::kSeveralTargets, "several_targets"},
    {ReasonCode::kOccluded, "occluded"},
    {ReasonCode::kCutByBorder, "cut_by_border"},
    {ReasonCode::kTooFewLayers, "too_few_layers"},
    {ReasonCode::kTooFewPoints, "too_few_points"},
    {ReasonCode::kPoorFit, "poor_fit"},
    {ReasonCode::kSizeMisfit, "size_misfit"},
    {ReasonCode::kDisagrees, "disagrees"},
    {ReasonCode::kNoCommonFeature, "no_common_feature"},
    {ReasonCode::kRejectedByOperator, "rejected_by_operator"},
    {ReasonCode::kTooFewPoses, "too_few_poses"},
    {ReasonCode::kDegenerate, "degenerate"},
    {ReasonCode::kNotConverged, "not_converged"},
    {ReasonCode::kIntrinsicsDominate, "intrinsics_dominate"},
    {ReasonCode::kUncertaintyIncomplete, "uncertainty_incomplete"},
    {ReasonCode::kIntrinsicsNotRefined, "intrinsics_not_refined"},
    {ReasonCode::kIntrinsicsFileRefuted, "intrinsics_file_refuted"},
    {ReasonCode::kTooUncertain, "too_uncertain"},
};

}  // namespace

const char* ReasonName(ReasonCode code) {
  return NameOfCode(kNames, code, "unspecified");
}

std::optional<ReasonCode> ReasonFromName(const std::string& name) {
  return CodeOfName(kNames, name);
}

}  // namespace ringcal
