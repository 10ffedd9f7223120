// SessionOptions: the principal point's names, and Check, every options struct the session
// hands on checked by its own.
#include <cmath>

#include "common/input_limits.h"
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
  // Stored whatever principal_point says (the session and result files keep it), so always a
  // pixel of some image.
  return OptionIn(why, "principal_point_x", principal_point_value.x(), 0, kMaxImageSidePx) &&
         OptionIn(why, "principal_point_y", principal_point_value.y(), 0, kMaxImageSidePx) &&
         OptionIn(why, "joint_radial_terms", joint_radial_terms, 0,
                  extrinsic::kMaxJointRadialTerms) &&
         lidar.Check(why) && camera.Check(why) && chessboard.Check(why) && plain_board.Check(why) &&
         solver.Check(why);
}

}  // namespace ringcal::pipeline
