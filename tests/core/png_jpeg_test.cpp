// PNG and JPEG through libpng and libjpeg (io/png_jpeg.h) read exactly as OpenCV's codecs read
// them, which ringcal used before; the other formats still go through OpenCV (the plugin); damaged
// files give a reason, never a crash.
#include "io/png_jpeg.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "common/status.h"
#include "io/image_io.h"
#include "test_util.h"

namespace ringcal {
namespace {

std::string Encoded(const std::string& ext, const cv::Mat& image, std::vector<int> params = {}) {
  std::vector<uchar> buffer;
  EXPECT_TRUE(cv::imencode(ext, image, buffer, params)) << ext;
  return std::string(buffer.begin(), buffer.end());
}

cv::Mat OpenCvRead(const std::string& bytes, bool gray) {
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  return cv::imdecode(raw, gray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
}

// A picture with smooth shading and noise, so that colour-to-grey and JPEG's rounding show.
cv::Mat Picture(int type) {
  cv::Mat m(61, 83, type);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(0, 40);
  const int top = CV_MAT_DEPTH(type) == CV_16U ? 65535 : 255;
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      for (int c = 0; c < m.channels(); ++c) {
        const int v = std::min(top, (x * 3 + y * (c + 1) * 2 + noise(rng)) * top / 400);
        if (CV_MAT_DEPTH(type) == CV_16U)
          m.ptr<uint16_t>(y)[x * m.channels() + c] = static_cast<uint16_t>(v);
        else
          m.ptr<uchar>(y)[x * m.channels() + c] = static_cast<uchar>(v);
      }
  return m;
}

double MaxDifference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  return cv::norm(a, b, cv::NORM_INF);
}

TEST(PngJpeg, ReadsEveryPngAndJpegAsOpenCvDoes) {
  struct Case {
    std::string ext;
    int type;
  };
  for (const Case& c :
       {Case{".png", CV_8UC1}, Case{".png", CV_8UC3}, Case{".png", CV_8UC4}, Case{".png", CV_16UC1},
        Case{".png", CV_16UC3}, Case{".jpg", CV_8UC1}, Case{".jpg", CV_8UC3}}) {
    const std::string bytes = Encoded(c.ext, Picture(c.type));
    for (const bool gray : {true, false}) {
      std::string why;
      const cv::Mat ours =
          c.ext == ".png" ? DecodePng(bytes, gray, &why) : DecodeJpeg(bytes, gray, &why);
      ASSERT_FALSE(ours.empty()) << c.ext << " " << c.type << ": " << why;
      EXPECT_EQ(MaxDifference(ours, OpenCvRead(bytes, gray)), 0.0)
          << c.ext << " type " << c.type << (gray ? " as grey" : " as colour");
    }
  }
  // An interlaced PNG cannot be written by OpenCV; a progressive JPEG can.
  const std::string progressive =
      Encoded(".jpg", Picture(CV_8UC3), {cv::IMWRITE_JPEG_PROGRESSIVE, 1});
  std::string why;
  EXPECT_EQ(MaxDifference(DecodeJpeg(progressive, false, &why), OpenCvRead(progressive, false)),
            0.0);
}

TEST(PngJpeg, WritesPicturesOpenCvReadsBack) {
  for (const int type : {CV_8UC1, CV_8UC3}) {
    const cv::Mat picture = Picture(type);
    std::string png, jpeg, why;
    ASSERT_TRUE(EncodePng(picture, &png, &why)) << why;
    EXPECT_EQ(MaxDifference(OpenCvRead(png, type == CV_8UC1), picture), 0.0);  // lossless
    ASSERT_TRUE(EncodeJpeg(picture, 95, &jpeg, &why)) << why;
    const cv::Mat back = OpenCvRead(jpeg, type == CV_8UC1);
    // The same quantisation as OpenCV's writer at the same quality: the same picture comes back.
    const std::string theirs = Encoded(".jpg", picture, {cv::IMWRITE_JPEG_QUALITY, 95});
    EXPECT_EQ(MaxDifference(back, OpenCvRead(theirs, type == CV_8UC1)), 0.0);
    EXPECT_GT(MaxDifference(back, picture), 0.0);  // it did go through JPEG
  }
  std::string out, why;
  EXPECT_FALSE(EncodePng(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0)), &out, &why));
  EXPECT_NE(why.find("8-bit"), std::string::npos);
}

TEST(PngJpeg, DamagedFilesGiveAReason) {
  for (const std::string ext : {".png", ".jpg"}) {
    const std::string bytes = Encoded(ext, Picture(CV_8UC3));
    for (const size_t keep : {bytes.size() / 2, size_t{40}}) {
      std::string cut = bytes.substr(0, keep), why;
      StatusCode code = StatusCode::kOk;
      const cv::Mat m =
          ext == ".png" ? DecodePng(cut, true, &why, &code) : DecodeJpeg(cut, true, &why, &code);
      // libjpeg pads a cut stream with grey and says so only as a warning: a picture, or a reason.
      if (m.empty()) {
        EXPECT_FALSE(why.empty()) << ext << " " << keep;
        EXPECT_EQ(code, StatusCode::kMalformed) << ext << " " << keep << ": " << why;
      }
    }
    std::string flipped = bytes, why;
    for (size_t i = 30; i < flipped.size(); i += 7) flipped[i] = static_cast<char>(~flipped[i]);
    (void)(ext == ".png" ? DecodePng(flipped, false, &why) : DecodeJpeg(flipped, false, &why));
  }
  std::string why;
  StatusCode code = StatusCode::kOk;
  const std::string png = Encoded(".png", Picture(CV_8UC1));
  EXPECT_TRUE(DecodePng(png.substr(0, png.size() / 2), true, &why, &code).empty());
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(code, StatusCode::kMalformed) << why;
}

TEST(PngJpeg, OtherFormatsStillReadThroughOpenCv) {
  const test::TempDir dir;
  const cv::Mat picture = Picture(CV_8UC3);
  for (const std::string ext : {".bmp", ".tiff", ".ppm"}) {
    const auto path = dir.path() / ("p" + ext);
    ASSERT_TRUE(WriteImage(path, picture).ok()) << ext;
    const auto back = ReadImage(path, ImageColor::kColor);
    ASSERT_TRUE(back.ok()) << ext << ": " << back.status().message();
    EXPECT_EQ(MaxDifference(*back, picture), 0.0) << ext;
  }
}

}  // namespace
}  // namespace ringcal
