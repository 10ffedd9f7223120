// The plugin behind io/opencv_codecs.h: OpenCV's imdecode and imencode behind two C entry points
// that io/opencv_codecs.cpp finds with dlsym.
#include <cstdio>
#include <new>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace {

void Say(char* why, size_t size, const std::string& text) {
  std::snprintf(why, size, "%s", text.c_str());
}

// What the entry points return (io/opencv_codecs.cpp reads it): 1 done, 0 not done (the reason
// in `why`), 2 not done because the picture is too large to hold.
constexpr int kDone = 1;
constexpr int kNotDone = 0;
constexpr int kTooLarge = 2;

}  // namespace

extern "C" __attribute__((visibility("default"))) int ringcal_opencv_decode(
    const unsigned char* data, size_t size, int gray, cv::Mat* out, char* why, size_t why_size) {
  try {
    const cv::Mat raw(1, static_cast<int>(size), CV_8UC1, const_cast<unsigned char*>(data));
    *out = cv::imdecode(raw, gray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    Say(why, why_size, "OpenCV cannot decode the image: " + e.msg);
    return kNotDone;
  } catch (const std::bad_alloc&) {  // a damaged header can claim a huge image
    Say(why, why_size, "OpenCV cannot decode the image: too large");
    return kTooLarge;
  }
  if (out->empty()) {
    Say(why, why_size, "OpenCV cannot decode the image (corrupt, truncated or unknown format)");
    return kNotDone;
  }
  return kDone;
}

extern "C" __attribute__((visibility("default"))) int ringcal_opencv_encode(
    const char* extension, const cv::Mat* image, std::string* out, char* why, size_t why_size) {
  std::vector<uchar> buffer;
  try {
    if (!cv::imencode(extension, *image, buffer)) {
      Say(why, why_size, "OpenCV cannot encode the image");
      return kNotDone;
    }
  } catch (const cv::Exception& e) {
    Say(why, why_size, "OpenCV cannot encode the image: " + e.msg);
    return kNotDone;
  }
  out->assign(buffer.begin(), buffer.end());
  return kDone;
}
