// KITTI .bin scans (float32 x, y, z, intensity records).
#include "fuzz_input.h"
#include "io/scan_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ringcal::ReadScan(ringcal::fuzz::WriteInput(data, size, "scan.bin"));
  return 0;
}
