// Camera images, through OpenCV (PNG, JPEG, or any format OpenCV reads).
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

#include "common/status.h"

namespace ringcal {

// The image as 8-bit grey (what detection works on) or colour (what the views show).
enum class ImageColor { kGray, kColor };
StatusOr<cv::Mat> ReadImage(const std::filesystem::path& path,
                            ImageColor color = ImageColor::kGray);

// Writes a PNG/JPEG (by extension) atomically.
Status WriteImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace ringcal
