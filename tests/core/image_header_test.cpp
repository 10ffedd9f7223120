// The size an image's header claims, read before decoding (io/image_header.h): right for every
// format ringcal decodes, and a claim past kMaxImagePixels refused whatever the format.
#include "io/image_header.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/status.h"

namespace ringcal {
namespace {

std::string Encoded(const std::string& ext, const cv::Mat& image) {
  std::vector<uchar> buffer;
  EXPECT_TRUE(cv::imencode(ext, image, buffer)) << ext;
  return std::string(buffer.begin(), buffer.end());
}

// The kind CheckImageHeader gives a refusal of `bytes`; kOk when it takes them.
StatusCode RefusalCode(const std::string& bytes) {
  StatusCode code = StatusCode::kOk;
  const std::string why = CheckImageHeader(bytes, &code);
  EXPECT_EQ(why.empty(), code == StatusCode::kOk) << why;
  return code;
}

TEST(ImageHeader, ReadsTheSizeOfEveryFormatRingcalDecodes) {
  const cv::Mat gray(37, 53, CV_8UC1, cv::Scalar(90));
  const cv::Mat colour(37, 53, CV_8UC3, cv::Scalar(10, 200, 30));
  struct Case {
    std::string ext, format;
    const cv::Mat* image;
  };
  for (const Case& c :
       {Case{".png", "PNG", &gray}, Case{".png", "PNG", &colour}, Case{".jpg", "JPEG", &gray},
        Case{".jpg", "JPEG", &colour}, Case{".bmp", "BMP", &colour}, Case{".tiff", "TIFF", &gray},
        Case{".tiff", "TIFF", &colour}, Case{".pgm", "PNM", &gray}, Case{".ppm", "PNM", &colour}}) {
    const std::string bytes = Encoded(c.ext, *c.image);
    const ImageHeader h = ReadImageHeader(bytes);
    EXPECT_EQ(h.format, c.format) << c.ext;
    EXPECT_EQ(h.width, 53u) << c.ext;
    EXPECT_EQ(h.height, 37u) << c.ext;
    EXPECT_EQ(CheckImageHeader(bytes), "") << c.ext;
  }
}

TEST(ImageHeader, RefusesOtherFormatsCutHeadersAndHugeClaims) {
  // Not a format ringcal reads.
  EXPECT_EQ(RefusalCode("GIF89a...."), StatusCode::kMalformed);
  EXPECT_EQ(ReadImageHeader("GIF89a....").format, "");
  EXPECT_EQ(RefusalCode(""), StatusCode::kMalformed);
  const std::string png = Encoded(".png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));
  // A header cut short: the format known, no size.
  EXPECT_EQ(RefusalCode(png.substr(0, 18)), StatusCode::kMalformed);
  EXPECT_EQ(ReadImageHeader(png.substr(0, 18)).format, "PNG");
  EXPECT_EQ(ReadImageHeader(png.substr(0, 18)).width, 0u);
  // A PGM one pixel past the bound, and one exactly at it.
  EXPECT_EQ(RefusalCode("P5 10001 10000 255\n"), StatusCode::kTooLarge);
  EXPECT_NE(CheckImageHeader("P5 10001 10000 255\n").find("100 megapixels"), std::string::npos);
  EXPECT_EQ(CheckImageHeader("P5 10000 10000 255\n"), "");
  EXPECT_EQ(RefusalCode("P5 10000 10000 255\n"), StatusCode::kOk);
  EXPECT_EQ(RefusalCode("P5 0 10 255\n"), StatusCode::kMalformed);  // no image size
  EXPECT_EQ(ReadImageHeader("P5 0 10 255\n").width, 0u);
}

}  // namespace
}  // namespace ringcal
