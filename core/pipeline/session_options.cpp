// SessionOptions: the principal point's names, and Check, every options struct the session
// hands on checked by its own.
#include <cmath>

#include "common/option_check.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

std::string ToString(PrincipalPoint p) {
  switch (p) {
    case PrincipalPoint::kAuto:
      return "auto";
    case PrincipalPoint::kFree:
      return "free";
    case PrincipalPoint::kCentre:
      return "centre";
    case PrincipalPoint::kGiven:
      return "given";
    case PrincipalPoint::kValue:
      return "value";
  }
  return "auto";
}

bool SessionOptions::Check(std::string* why) const {
  if (principal_point == PrincipalPoint::kValue && !principal_point_value.allFinite()) {
    if (why) *why = "principal_point_value is not a finite point";
    return false;
  }
  return OptionIn(why, "joint_radial_terms", joint_radial_terms, 0,
                  extrinsic::kMaxJointRadialTerms) &&
         lidar.Check(why) && camera.Check(why) && chessboard.Check(why) && plain_board.Check(why) &&
         solver.Check(why);
}

}  // namespace ringcal::pipeline
