// The size an image file claims, read from its header before any decoder sees it. A decoder
// allocates the whole picture from the header, so a 100-byte PNG claiming 60,000 x 60,000 pixels
// would ask for gigabytes; ringcal refuses such a file by its header instead.
#pragma once

#include <cstddef>
#include <string>

#include "common/status.h"

namespace ringcal {

// The largest picture ringcal decodes, in pixels: 100 megapixels, past any camera on a vehicle
// or robot rig (8K video is 33 MP), and 300 MB decoded in colour.
constexpr size_t kMaxImagePixels = 100'000'000;

struct ImageHeader {
  std::string format;  // "PNG", "JPEG", "BMP", "TIFF", "PNM"; "" when none of them
  size_t width = 0, height = 0;
};

// Reads the format and claimed size of a PNG, JPEG, BMP, TIFF or PNM (PGM, PPM, PBM) file.
// `format` stays empty for any other content; `width`/`height` stay 0 when the header is cut
// short or says nothing.
ImageHeader ReadImageHeader(const std::string& bytes);

// "" when ringcal may hand `bytes` to a decoder: a format it reads, a size in the header, at
// most kMaxImagePixels. Otherwise the reason, for a message that names the file, and its kind in
// *code when given (kMalformed: not an image or a header cut short; kTooLarge: beyond a limit).
std::string CheckImageHeader(const std::string& bytes, StatusCode* code = nullptr);

}  // namespace ringcal
