// A one-line progress display on a terminal (stderr); silent when stderr is not a terminal.
#pragma once

#include <string>

namespace ringcal::cli {

class ProgressLine {
 public:
  ProgressLine();
  ~ProgressLine();
  void Update(const std::string& stage, double fraction);
  void Done();

 private:
  bool tty_;
  bool shown_ = false;
};

}  // namespace ringcal::cli
