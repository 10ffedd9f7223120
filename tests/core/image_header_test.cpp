// The size an image's header claims, read before decoding (io/image_header.h): right for every
// format ringcal decodes, and a claim past kMaxImagePixels refused whatever the format.
#include "io/image_header.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace ringcal {
namespace {

std::string Encoded(const std::string& ext, const cv::Mat& image) {
  std::vector<uchar> buffer;
  EXPECT_TRUE(cv::imencode(ext, image, buffer)) << ext;
  return std::string(buffer.begin(), buffer.end());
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
  EXPECT_NE(CheckImageHeader("GIF89a....").find("not an image ringcal reads"), std::string::npos);
  EXPECT_NE(CheckImageHeader("").find("not an image ringcal reads"), std::string::npos);
  const std::string png = Encoded(".png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)));
  EXPECT_NE(CheckImageHeader(png.substr(0, 18)).find("cut short"), std::string::npos);
  // A PGM one pixel past the bound, and one exactly at it.
  EXPECT_NE(CheckImageHeader("P5 10001 10000 255\n").find("more than the 100 megapixels"),
            std::string::npos);
  EXPECT_EQ(CheckImageHeader("P5 10000 10000 255\n"), "");
  EXPECT_NE(CheckImageHeader("P5 0 10 255\n").find("no image size"), std::string::npos);
}

}  // namespace
}  // namespace ringcal
