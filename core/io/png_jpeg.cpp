#include "io/png_jpeg.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

namespace ringcal {

namespace {

// libpng and libjpeg report errors by longjmp: every object with a destructor is made before the
// setjmp, and nothing between it and the library calls owns memory of its own.

// What libpng reads from or writes to, and its last error.
struct PngState {
  const std::string* in = nullptr;
  size_t at = 0;
  std::string* out = nullptr;
  char message[200] = {0};
};

void PngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<PngState*>(png_get_io_ptr(png));
  if (s->in->size() - s->at < n) png_error(png, "the file is cut short");
  std::memcpy(out, s->in->data() + s->at, n);
  s->at += n;
}

void PngWrite(png_structp png, png_bytep data, png_size_t n) {
  static_cast<PngState*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(data), n);
}

void PngError(png_structp png, png_const_charp message) {
  auto* s = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(s->message, sizeof s->message, "%s", message);
  png_longjmp(png, 1);
}

void PngWarning(png_structp, png_const_charp) {}  // a damaged chunk that does not matter

void PngFlush(png_structp) {}

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {0};
};

void JpegExit(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}

void JpegQuiet(j_common_ptr, int) {}  // warnings (a corrupt stretch the decoder mends)

// libjpeg's error manager, its errors jumping to e->jump and its warnings kept quiet.
jpeg_error_mgr* QuietErrors(JpegError* e) {
  jpeg_error_mgr* manager = jpeg_std_error(&e->manager);
  manager->error_exit = JpegExit;
  manager->emit_message = JpegQuiet;
  return manager;
}

bool EightBitPicture(const cv::Mat& image, std::string* why) {
  if (WritableAsPngOrJpeg(image) && !image.empty()) return true;
  *why = "only 8-bit grey or colour pictures are written as PNG or JPEG here";
  return false;
}

}  // namespace

bool WritableAsPngOrJpeg(const cv::Mat& image) {
  return image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3);
}

cv::Mat DecodePng(const std::string& bytes, bool gray, std::string* why, StatusCode* code) {
  PngState state;
  state.in = &bytes;
  cv::Mat image;
  std::vector<png_bytep> rows;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, PngError, PngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    *why = "libpng could not start";
    if (code) *code = StatusCode::kInternal;
    return {};
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    *why = std::string("cannot decode the PNG (damaged): ") + state.message;
    if (code) *code = StatusCode::kMalformed;
    return {};
  }
  png_set_read_fn(png, &state, PngRead);
  png_read_info(png, info);
  const png_byte colour = png_get_color_type(png, info);
  // OpenCV's PNG decoder's transforms, so that a picture reads the same as it did through it.
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_packing(png);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour & PNG_COLOR_MASK_COLOR) == 0 && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  const bool colour_file = (colour & PNG_COLOR_MASK_COLOR) != 0 || colour == PNG_COLOR_TYPE_PALETTE;
  if (gray && colour_file) png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  if (!gray && !colour_file) png_set_gray_to_rgb(png);
  if (!gray) png_set_bgr(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info),
                    height = png_get_image_height(png, info);
  const int channels = png_get_channels(png, info);
  if (channels != (gray ? 1 : 3)) {
    png_destroy_read_struct(&png, &info, nullptr);
    *why = "the PNG has an unexpected channel layout";
    if (code) *code = StatusCode::kUnsupported;
    return {};
  }
  // The header's size was bounded before any decoding (io/image_header.h).
  image.create(static_cast<int>(height), static_cast<int>(width), gray ? CV_8UC1 : CV_8UC3);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.ptr<png_byte>(static_cast<int>(y));
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

cv::Mat DecodeJpeg(const std::string& bytes, bool gray, std::string* why, StatusCode* code) {
  cv::Mat image;
  jpeg_decompress_struct info;
  JpegError error;
  info.err = QuietErrors(&error);
  if (setjmp(error.jump)) {
    jpeg_destroy_decompress(&info);
    *why = std::string("cannot decode the JPEG (damaged): ") + error.message;
    if (code) *code = StatusCode::kMalformed;
    image.release();
    return {};
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    jpeg_destroy_decompress(&info);
    return {};  // OpenCV's decoder converts CMYK; it takes this one
  }
  info.out_color_space = gray ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&info);
  image.create(static_cast<int>(info.output_height), static_cast<int>(info.output_width),
               gray ? CV_8UC1 : CV_8UC3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = image.ptr<JSAMPLE>(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return image;
}

bool EncodePng(const cv::Mat& image, std::string* out, std::string* why) {
  if (!EightBitPicture(image, why)) return false;
  PngState state;
  state.out = out;
  out->clear();
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y)
    rows[static_cast<size_t>(y)] = const_cast<png_bytep>(image.ptr<png_byte>(y));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, PngError, PngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    *why = "libpng could not start";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    *why = std::string("libpng could not encode the picture: ") + state.message;
    return false;
  }
  png_set_write_fn(png, &state, PngWrite, PngFlush);
  // OpenCV's default: the fastest compression, run-length strategy (camera pictures and overlays
  // compress about as well with it, several times faster).
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8,
               image.channels() == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (image.channels() == 3) png_set_bgr(png);
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool EncodeJpeg(const cv::Mat& image, int quality, std::string* out, std::string* why) {
  if (!EightBitPicture(image, why)) return false;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_compress_struct info;
  JpegError error;
  info.err = QuietErrors(&error);
  if (setjmp(error.jump)) {
    jpeg_destroy_compress(&info);
    std::free(buffer);
    *why = std::string("libjpeg could not encode the picture: ") + error.message;
    return false;
  }
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = static_cast<JDIMENSION>(image.cols);
  info.image_height = static_cast<JDIMENSION>(image.rows);
  info.input_components = image.channels();
  info.in_color_space = image.channels() == 1 ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, std::clamp(quality, 1, 100), TRUE);
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.ptr<JSAMPLE>(static_cast<int>(info.next_scanline)));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  out->assign(reinterpret_cast<const char*>(buffer), size);
  jpeg_destroy_compress(&info);
  std::free(buffer);
  return true;
}

}  // namespace ringcal
