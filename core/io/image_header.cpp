#include "io/image_header.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>

#include "common/input_limits.h"

namespace ringcal {

namespace {

// Unsigned integers at `at`, big- or little-endian; 0 past the end of the bytes.
uint32_t Be(const std::string& b, size_t at, size_t n) {
  if (at + n > b.size()) return 0;
  uint32_t v = 0;
  for (size_t i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}
uint32_t Le(const std::string& b, size_t at, size_t n) {
  if (at + n > b.size()) return 0;
  uint32_t v = 0;
  for (size_t i = n; i-- > 0;) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

bool StartsWith(const std::string& b, const char* magic, size_t n) {
  return b.size() >= n && b.compare(0, n, magic, n) == 0;
}

void Png(const std::string& b, ImageHeader* h) {
  // The signature, then the IHDR chunk: length, "IHDR", width, height (big-endian).
  if (b.size() < 24 || b.compare(12, 4, "IHDR") != 0) return;
  h->width = Be(b, 16, 4);
  h->height = Be(b, 20, 4);
}

void Jpeg(const std::string& b, ImageHeader* h) {
  // Marker segments after SOI, each FF xx and a big-endian length, up to the first start of
  // frame (SOF0..SOF15 but DHT C4, JPG C8 and DAC CC), which holds height then width.
  size_t at = 2;
  while (at + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) return;
    const unsigned marker = static_cast<unsigned char>(b[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      at += 2;  // markers without a length
      continue;
    }
    if (marker == 0xDA || marker == 0xD9) return;  // scan data or end before any frame
    const size_t length = Be(b, at + 2, 2);
    if (length < 2) return;
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      h->height = Be(b, at + 5, 2);
      h->width = Be(b, at + 7, 2);
      return;
    }
    at += 2 + length;
  }
}

void Bmp(const std::string& b, ImageHeader* h) {
  // The file header (14 bytes), then the DIB header: its size says which kind it is.
  const uint32_t dib = Le(b, 14, 4);
  if (dib == 12) {  // OS/2 BITMAPCOREHEADER: 16-bit sizes
    h->width = Le(b, 18, 2);
    h->height = Le(b, 20, 2);
    return;
  }
  const auto w = static_cast<int32_t>(Le(b, 18, 4)), ht = static_cast<int32_t>(Le(b, 22, 4));
  h->width = static_cast<size_t>(std::llabs(w));
  h->height = static_cast<size_t>(std::llabs(ht));  // negative: stored top-down
}

void Tiff(const std::string& b, ImageHeader* h) {
  // The first image file directory: ImageWidth (256) and ImageLength (257), SHORT or LONG.
  const bool le = b[0] == 'I';
  auto get = [&](size_t at, size_t n) { return le ? Le(b, at, n) : Be(b, at, n); };
  const size_t ifd = get(4, 4);
  const size_t entries = get(ifd, 2);
  for (size_t i = 0; i < entries; ++i) {
    const size_t e = ifd + 2 + 12 * i;
    if (e + 12 > b.size()) return;
    const uint32_t tag = get(e, 2), type = get(e + 2, 2);
    const uint32_t value = type == 3 ? get(e + 8, 2) : get(e + 8, 4);
    if (tag == 256) h->width = value;
    if (tag == 257) h->height = value;
  }
}

void Pnm(const std::string& b, ImageHeader* h) {
  // "P1".."P6", then width and height as decimal text, with # comments to the line's end.
  size_t at = 2;
  size_t values[2] = {0, 0};
  for (size_t& v : values) {
    while (at < b.size() && (std::isspace(static_cast<unsigned char>(b[at])) || b[at] == '#')) {
      if (b[at] == '#')
        while (at < b.size() && b[at] != '\n') ++at;
      else
        ++at;
    }
    size_t digits = 0;
    for (; at < b.size() && std::isdigit(static_cast<unsigned char>(b[at])); ++at, ++digits) {
      if (digits == 9) return;  // more than a billion: no real size; left at 0, refused
      v = v * 10 + static_cast<size_t>(b[at] - '0');
    }
    if (digits == 0) return;
  }
  h->width = values[0];
  h->height = values[1];
}

}  // namespace

ImageHeader ReadImageHeader(const std::string& b) {
  ImageHeader h;
  if (StartsWith(b, "\x89PNG\r\n\x1a\n", 8)) {
    h.format = "PNG";
    Png(b, &h);
  } else if (StartsWith(b, "\xFF\xD8", 2)) {
    h.format = "JPEG";
    Jpeg(b, &h);
  } else if (StartsWith(b, "BM", 2)) {
    h.format = "BMP";
    Bmp(b, &h);
  } else if (StartsWith(b, "II*\0", 4) || StartsWith(b, "MM\0*", 4)) {
    h.format = "TIFF";
    Tiff(b, &h);
  } else if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') {
    h.format = "PNM";
    Pnm(b, &h);
  }
  return h;
}

std::string CheckImageHeader(const std::string& bytes, StatusCode* code) {
  auto refuse = [code](StatusCode kind, std::string why) {
    if (code) *code = kind;
    return why;
  };
  const ImageHeader h = ReadImageHeader(bytes);
  if (h.format.empty())
    return refuse(StatusCode::kMalformed,
                  "not an image ringcal reads (PNG, JPEG, BMP, TIFF, PGM/PPM/PBM)");
  if (h.width == 0 || h.height == 0)
    return refuse(StatusCode::kMalformed,
                  "the " + h.format + " header is cut short or gives no image size");
  if (h.width > static_cast<size_t>(kMaxImageSidePx) ||
      h.height > static_cast<size_t>(kMaxImageSidePx))
    return refuse(StatusCode::kTooLarge,
                  "the " + h.format + " header claims " + std::to_string(h.width) + " x " +
                      std::to_string(h.height) + " pixels, wider or taller than the " +
                      std::to_string(kMaxImageSidePx) + " ringcal reads");
  if (h.width > kMaxImagePixels / h.height)
    return refuse(StatusCode::kTooLarge,
                  "the " + h.format + " header claims " + std::to_string(h.width) + " x " +
                      std::to_string(h.height) + " pixels, more than the " +
                      std::to_string(kMaxImagePixels / 1'000'000) + " megapixels ringcal decodes");
  return "";
}

}  // namespace ringcal
