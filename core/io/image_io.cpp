#include "io/image_io.h"

#include "common/files.h"
#include "io/image_header.h"
#include "io/opencv_codecs.h"
#include "io/png_jpeg.h"

namespace ringcal {

namespace {

// OpenCV's default JPEG quality, what imwrite gave the JPEGs ringcal wrote before.
constexpr int kJpegQuality = 95;

}  // namespace

StatusOr<cv::Mat> ReadImage(const std::filesystem::path& path, ImageColor color) {
  // Decoding from bytes we read ourselves tells "missing" apart from "corrupt".
  auto bytes = ReadFileBytes(path);
  if (!bytes) return bytes.status();
  if (bytes->empty())
    return Status::Error(StatusCode::kMalformed, FileError(path, "the image file is empty"));
  // The decoders allocate what the header claims: the claim is bounded first.
  StatusCode code = StatusCode::kMalformed;
  if (const std::string why = CheckImageHeader(*bytes, &code); !why.empty())
    return Status::Error(code, FileError(path, why));
  const bool gray = color == ImageColor::kGray;
  const std::string format = ReadImageHeader(*bytes).format;
  if (format == "PNG" || format == "JPEG") {
    std::string why;
    cv::Mat image = format == "PNG" ? DecodePng(*bytes, gray, &why, &code)
                                    : DecodeJpeg(*bytes, gray, &why, &code);
    if (!image.empty()) return image;
    if (!why.empty()) return Status::Error(code, FileError(path, why));
  }
  auto image = OpenCvDecode(*bytes, gray);
  if (!image) return Status::Error(image.code(), FileError(path, image.status().message()));
  return image;
}

StatusOr<std::string> EncodeImage(const std::filesystem::path& path, const cv::Mat& image) {
  const std::string ext = LowerExtension(path).empty() ? ".png" : LowerExtension(path);
  std::string bytes, why;
  const bool eight_bit = WritableAsPngOrJpeg(image);
  if (ext == ".png" && eight_bit) {
    if (!EncodePng(image, &bytes, &why))
      return Status::Error(StatusCode::kWriteFailed, FileError(path, why));
    return bytes;
  }
  if ((ext == ".jpg" || ext == ".jpeg") && eight_bit) {
    if (!EncodeJpeg(image, kJpegQuality, &bytes, &why))
      return Status::Error(StatusCode::kWriteFailed, FileError(path, why));
    return bytes;
  }
  auto encoded = OpenCvEncode(ext, image);
  if (!encoded) return Status::Error(encoded.code(), FileError(path, encoded.status().message()));
  return encoded;
}

Status WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  auto bytes = EncodeImage(path, image);
  if (!bytes) return bytes.status();
  return WriteFileAtomically(path, *bytes);
}

}  // namespace ringcal
