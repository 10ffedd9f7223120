// SessionOptions::Check: every options struct the session hands on, each checked by its own.
#include <cmath>

#include "pipeline/session.h"

namespace ringcal::pipeline {

bool SessionOptions::Check(std::string* why) const {
  if (principal_point == PrincipalPoint::kValue && !principal_point_value.allFinite()) {
    if (why) *why = "principal_point_value is not a finite point";
    return false;
  }
  return lidar.Check(why) && camera.Check(why) && chessboard.Check(why) && plain_board.Check(why) &&
         solver.Check(why);
}

}  // namespace ringcal::pipeline
