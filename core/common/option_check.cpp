#include "common/option_check.h"

#include <cmath>
#include <cstdio>

namespace ringcal {

namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

bool Refuse(std::string* why, const std::string& field, double value, const std::string& should) {
  if (why) *why = field + " is " + Number(value) + ": it should be " + should;
  return false;
}

}  // namespace

bool OptionIn(std::string* why, const std::string& field, double value, double lo, double hi) {
  return (value >= lo && value <= hi) ||
         Refuse(why, field, value, "from " + Number(lo) + " to " + Number(hi));
}

bool OptionAtLeast(std::string* why, const std::string& field, double value, double lo) {
  return (value >= lo && std::isfinite(value)) ||
         Refuse(why, field, value, "at least " + Number(lo));
}

bool OptionAbove(std::string* why, const std::string& field, double value, double lo) {
  return (value > lo && std::isfinite(value)) ||
         Refuse(why, field, value, "more than " + Number(lo));
}

}  // namespace ringcal
