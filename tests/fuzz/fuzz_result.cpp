// Result files, JSON and YAML: the reader picks its parser by extension, so the first byte picks
// the extension and the rest is the file.
#include "fuzz_input.h"
#include "io/result.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const char* name = (data[0] & 1) != 0 ? "result.yaml" : "result.json";
  (void)ringcal::ReadResult(ringcal::fuzz::WriteInput(data + 1, size - 1, name));
  return 0;
}
