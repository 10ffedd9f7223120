// Workbench session files (.ringcal): the dataset reference, rejections, options and the saved
// result with its summary.
#include "fuzz_input.h"
#include "pipeline/session_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ringcal::pipeline::ReadSessionFile(ringcal::fuzz::WriteInput(data, size, "work.ringcal"));
  return 0;
}
