// Images: our checks (regular file, size, the pixel count its header claims), then OpenCV's
// decoders, which pick the format from the content whatever the extension says.
#include "fuzz_input.h"
#include "io/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ringcal::ReadImage(ringcal::fuzz::WriteInput(data, size, "image.png"),
                           ringcal::ImageColor::kGray);
  return 0;
}
