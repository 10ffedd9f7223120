// Camera images: PNG and JPEG through libpng and libjpeg (io/png_jpeg.h), BMP, TIFF and PNM
// through OpenCV (io/opencv_codecs.h); each header's claimed size bounded first
// (io/image_header.h).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "common/status.h"

namespace ringcal {

// The image as 8-bit grey (what detection works on) or colour (what the views show).
enum class ImageColor { kGray, kColor };
StatusOr<cv::Mat> ReadImage(const std::filesystem::path& path,
                            ImageColor color = ImageColor::kGray);

// The bytes of `image` in the format `path`'s extension names (PNG without one).
StatusOr<std::string> EncodeImage(const std::filesystem::path& path, const cv::Mat& image);
// Writes a PNG/JPEG (by extension) atomically.
Status WriteImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace ringcal
