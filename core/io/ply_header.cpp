#include "io/ply_header.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "common/files.h"

namespace ringcal {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxProperties = 1024;  // per element: far past any scanner's fields

// Bytes of a PLY scalar type, 0 for a name that is not one.
size_t TypeBytes(const std::string& type) {
  static const std::map<std::string, size_t> bytes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = bytes.find(type);
  return it == bytes.end() ? 0 : it->second;
}

struct Element {
  double count = 0;
  size_t properties = 0, binary_bytes = 0;  // the least bytes of one record
};

}  // namespace

Status CheckPlyClaim(const fs::path& path) {
  const std::string head = ReadFileHead(path, kMaxCloudHeaderBytes);
  std::istringstream in(head);
  std::string line, format;
  size_t read = 0;
  std::vector<Element> elements;
  bool ended = false;
  for (size_t n = 0; std::getline(in, line) && !in.eof(); ++n) {
    read += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (n == 0) {
      if (key != "ply")
        return Status::Error(StatusCode::kMalformed, "not a PLY file (no 'ply' on its first line)");
    } else if (key == "format") {
      words >> format;
    } else if (key == "element") {
      std::string name, count;
      words >> name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos ||
          count.size() > 12)
        return Status::Error(StatusCode::kMalformed, "not a readable PLY file (element '" + name +
                                                         "' has the count '" + count + "')");
      elements.push_back({std::stod(count), 0, 0});
    } else if (key == "property") {
      if (elements.empty())
        return Status::Error(StatusCode::kMalformed,
                             "not a readable PLY file (a property before any element)");
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // the type of its count, which a record holds at least
      const size_t bytes = TypeBytes(type);
      if (bytes == 0)
        return Status::Error(StatusCode::kMalformed,
                             "not a readable PLY file (property type '" + type + "')");
      Element& e = elements.back();
      if (++e.properties > kMaxProperties)
        return Status::Error(StatusCode::kTooLarge,
                             "not a readable PLY file (too many properties)");
      e.binary_bytes += bytes;  // a list: its count at least
    } else if (key == "end_header") {
      ended = true;
      break;
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      return Status::Error(StatusCode::kMalformed,
                           "not a readable PLY file (header line " + std::to_string(n + 1) +
                               " is not format, element, property, comment or end_header)");
    }
  }
  // A header that fills the megabyte read is too long; one that stops short, cut short.
  if (!ended)
    return Status::Error(
        head.size() >= kMaxCloudHeaderBytes ? StatusCode::kTooLarge : StatusCode::kMalformed,
        "not a readable PLY file (no end_header in its first megabyte)");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    return Status::Error(format.empty() ? StatusCode::kMalformed : StatusCode::kUnsupported,
                         "not a readable PLY file (format '" + format + "')");
  std::error_code ec;
  const auto size = static_cast<double>(fs::file_size(path, ec));
  const double body = size > static_cast<double>(read) ? size - static_cast<double>(read) : 0;
  double need = 0;
  for (const Element& e : elements)
    // A record without properties still takes a line of ASCII, and a byte (PCL loops over it
    // all the same: four billion empty records are minutes of work).
    need += e.count * static_cast<double>(format == "ascii" ? kMinAsciiValueBytes *
                                                                  std::max<size_t>(1, e.properties)
                                                            : std::max<size_t>(1, e.binary_bytes));
  if (need > body + 1)
    return Status::Error(StatusCode::kInconsistent,
                         "the PLY header claims more records than its " +
                             std::to_string(static_cast<long long>(body)) + " bytes of " + format +
                             " data can hold (a damaged or hostile file)");
  return Status::Ok();
}

}  // namespace ringcal
