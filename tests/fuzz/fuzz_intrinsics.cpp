// Intrinsics files in every form ringcal reads (OpenCV FileStorage, ROS calibration, a CameraInfo
// message, a Kalibr camchain): the form is told from the content, so one target covers them all.
#include "fuzz_input.h"
#include "io/intrinsics_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ringcal::ReadIntrinsics(ringcal::fuzz::WriteInput(data, size, "camera.yaml"));
  return 0;
}
