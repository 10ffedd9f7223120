// The dataset manifest (dataset.yaml): its YAML, target, poses, ids and boxes.
#include "fuzz_input.h"
#include "io/dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = ringcal::fuzz::WriteInput(data, size, "dataset.yaml");
  std::vector<std::string> warnings;
  (void)ringcal::ReadDatasetManifest(path, &warnings);
  return 0;
}
