// ringcal: the command-line face of the calibration engine (see `ringcal --help`).
#include "cli/cli_app.h"

int main(int argc, char** argv) {
  return ringcal::cli::Run(argc, argv);
}
