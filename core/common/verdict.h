// Whether an estimate can be used and, when it cannot, why in the user's terms. Every summary of
// a detection, a fit or a solve is one, so that callers read the same two fields everywhere; a
// summary that says more (the calibration's outcome, a pose's leave-one-out) adds it beside.
#pragma once

#include <string>

namespace ringcal {

struct Verdict {
  bool usable = false;
  std::string verdict;  // why it cannot be used; when usable, empty or the word "ok"
};

}  // namespace ringcal
