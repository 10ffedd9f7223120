// OpenCV's image codecs for the formats io/png_jpeg.h leaves to them (BMP, TIFF, PNM, a CMYK
// JPEG). They live in a plugin (opencv_codecs_plugin.cpp) loaded on first use, so that a run that
// reads only PNG and JPEG never loads the 120 libraries OpenCV's codecs link (GDAL among them).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "common/status.h"

namespace ringcal {

// The picture as 8-bit grey or BGR, or why OpenCV cannot decode it (no file name in the message).
StatusOr<cv::Mat> OpenCvDecode(const std::string& bytes, bool gray);
// The bytes of `image` in the format of `extension` (".bmp", ".tiff", ...).
StatusOr<std::string> OpenCvEncode(const std::string& extension, const cv::Mat& image);

// The plugin's file name, and the directory (relative to the executable's) it is installed in.
constexpr const char* kOpenCvCodecsPlugin = "ringcal_opencv_codecs.so";
constexpr const char* kOpenCvCodecsInstallDir = "../lib/ringcal";

}  // namespace ringcal
