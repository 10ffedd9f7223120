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

}  // namespace

extern "C" __attribute__((visibility("default"))) int ringcal_opencv_decode(
    const unsigned char* data, size_t size, int gray, cv::Mat* out, char* why, size_t why_size) {
  try {
    const cv::Mat raw(1, static_cast<int>(size), CV_8UC1, const_cast<unsigned char*>(data));
    *out = cv::imdecode(raw, gray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    Say(why, why_size, "OpenCV cannot decode the image: " + e.msg);
    return 0;
  } catch (const std::bad_alloc&) {  // a damaged header can claim a huge image
    Say(why, why_size, "OpenCV cannot decode the image: too large");
    return 0;
  }
  if (out->empty()) {
    Say(why, why_size, "OpenCV cannot decode the image (corrupt, truncated or unknown format)");
    return 0;
  }
  return 1;
}

extern "C" __attribute__((visibility("default"))) int ringcal_opencv_encode(
    const char* extension, const cv::Mat* image, std::string* out, char* why, size_t why_size) {
  std::vector<uchar> buffer;
  try {
    if (!cv::imencode(extension, *image, buffer)) {
      Say(why, why_size, "OpenCV cannot encode the image");
      return 0;
    }
  } catch (const cv::Exception& e) {
    Say(why, why_size, "OpenCV cannot encode the image: " + e.msg);
    return 0;
  }
  out->assign(buffer.begin(), buffer.end());
  return 1;
}
