// PCD scans (ASCII, binary, binary_compressed): our checks of the header against the body, then
// PCL's reader.
#include "fuzz_input.h"
#include "io/scan_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ringcal::ReadScan(ringcal::fuzz::WriteInput(data, size, "scan.pcd"));
  return 0;
}
