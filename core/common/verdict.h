// Whether an estimate can be used and, when it cannot, why in the user's terms. Every summary of
// a detection, a fit or a solve is one, so that callers read the same two fields everywhere; a
// summary that says more (the calibration's outcome, a pose's leave-one-out) adds it beside.
#pragma once

#include <string>
#include <utility>

#include "common/reason.h"

namespace ringcal {

struct Verdict {
  bool usable = false;
  std::string verdict;  // why it cannot be used; when usable, empty or the word "ok"
  ReasonCode code = ReasonCode::kUnspecified;  // the same as a code; kOk when usable

  // Not usable, for this reason: the code and the words set together.
  void Refuse(ReasonCode why_code, std::string why) {
    usable = false;
    code = why_code;
    verdict = std::move(why);
  }
  void Accept() {
    usable = true;
    code = ReasonCode::kOk;
    verdict = "ok";
  }
  // Another estimate's refusal taken as this one's (a part's verdict is the whole's).
  void RefuseAs(const Verdict& part) { Refuse(part.code, part.verdict); }
};

}  // namespace ringcal
