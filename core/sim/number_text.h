// Numbers as the simulator's messages and `ringcal simulate --help` write them, so that a message
// stating a limit or a default is built from the constant it states and cannot drift from it.
#pragma once

#include <cstdio>
#include <string>

namespace ringcal::sim {

// The shortest text of up to 15 significant digits: "0.02", "80", "1000", "2000000".
inline std::string NumberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  return text;
}

}  // namespace ringcal::sim
