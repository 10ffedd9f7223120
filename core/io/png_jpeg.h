// PNG and JPEG, the formats cameras and bag extractors write, through libpng and libjpeg-turbo
// directly. OpenCV's image codecs bring GDAL and some 120 libraries with them, whose loading cost
// every `ringcal` run a sixth of a second before it read anything; they stay for the rarer
// formats (io/opencv_codecs.h). The conversions are OpenCV's own: colour to grey with the weights
// 0.299, 0.587, 0.114, 16 bits to 8, palettes expanded, alpha dropped, colour in BGR order.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "common/status.h"

namespace ringcal {

// The picture in `bytes`, 8-bit grey (CV_8UC1) or BGR (CV_8UC3). Empty, with *why set (and its
// kind in *code when given), when the bytes are damaged; empty with *why left empty when this
// codec does not take the file (a CMYK JPEG, say) and another decoder should.
cv::Mat DecodePng(const std::string& bytes, bool gray, std::string* why,
                  StatusCode* code = nullptr);
cv::Mat DecodeJpeg(const std::string& bytes, bool gray, std::string* why,
                   StatusCode* code = nullptr);

// Whether EncodePng and EncodeJpeg take the picture's kind: 8-bit grey or BGR.
bool WritableAsPngOrJpeg(const cv::Mat& image);
// The file's bytes of an 8-bit grey or BGR picture; false (and *why) for any other picture.
bool EncodePng(const cv::Mat& image, std::string* out, std::string* why);
// quality: 1..100, as OpenCV's IMWRITE_JPEG_QUALITY (95 its default).
bool EncodeJpeg(const cv::Mat& image, int quality, std::string* out, std::string* why);

}  // namespace ringcal
