#include "io/image_io.h"

#include <new>
#include <opencv2/imgcodecs.hpp>

#include "common/files.h"
#include "io/image_header.h"

namespace ringcal {

StatusOr<cv::Mat> ReadImage(const std::filesystem::path& path, ImageColor color) {
  // Decoding from bytes we read ourselves tells "missing" apart from "corrupt".
  auto bytes = ReadFileBytes(path);
  if (!bytes) return bytes.status();
  if (bytes->empty()) return Status::Error(FileError(path, "the image file is empty"));
  // The decoders allocate what the header claims: the claim is bounded first.
  if (const std::string why = CheckImageHeader(*bytes); !why.empty())
    return Status::Error(FileError(path, why));
  cv::Mat image;
  try {
    const cv::Mat raw(1, static_cast<int>(bytes->size()), CV_8UC1, bytes->data());
    image = cv::imdecode(raw, color == ImageColor::kGray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return Status::Error(FileError(path, "OpenCV cannot decode the image: " + e.msg));
  } catch (const std::bad_alloc&) {  // a damaged header can claim a huge image
    return Status::Error(FileError(path, "OpenCV cannot decode the image: too large"));
  }
  if (image.empty())
    return Status::Error(
        FileError(path, "OpenCV cannot decode the image (corrupt, truncated or unknown format)"));
  return image;
}

StatusOr<std::string> EncodeImage(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uchar> buffer;
  try {
    if (!cv::imencode(LowerExtension(path).empty() ? ".png" : LowerExtension(path), image, buffer))
      return Status::Error(FileError(path, "OpenCV cannot encode the image"));
  } catch (const cv::Exception& e) {
    return Status::Error(FileError(path, "OpenCV cannot encode the image: " + e.msg));
  }
  return std::string(buffer.begin(), buffer.end());
}

Status WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  auto bytes = EncodeImage(path, image);
  if (!bytes) return bytes.status();
  return WriteFileAtomically(path, *bytes);
}

}  // namespace ringcal
