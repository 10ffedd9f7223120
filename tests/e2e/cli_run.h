// Runs the `ringcal` binary with arguments, capturing its exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "test_util.h"

namespace ringcal::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline CliRun Ringcal(const std::string& args, const TempDir& dir) {
  const std::string cmd = std::string(RINGCAL_CLI) + " " + args + " >" + (dir / "out").string() +
                          " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadText(dir / "out");
  r.err = ReadText(dir / "err");
  return r;
}

}  // namespace ringcal::test
