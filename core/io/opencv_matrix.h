// The size check every OpenCV FileStorage matrix ringcal reads passes first: OpenCV allocates
// rows x cols from the file's own claim before it reads a value, so a file claiming a billion
// columns would ask for gigabytes.
#pragma once

#include <opencv2/core/persistence.hpp>
#include <string>

#include "common/status.h"

namespace ringcal {

// Ok when `node` is an OpenCV matrix (rows, cols, data) of at most `max_values` values, as many
// as rows x cols; otherwise why not, naming `key` (no file name: the caller adds it).
Status CheckOpenCvMatrix(const cv::FileNode& node, const std::string& key, int max_values);

}  // namespace ringcal
