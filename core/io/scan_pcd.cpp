// PCD and PLY scans through PCL's readers (pcl::PCLPointCloud2, so that any field layout works).
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "common/files.h"
#include "common/input_limits.h"
#include "common/quiet_libraries.h"
#include "common/staged_outputs.h"
#include "common/text_limits.h"
#include "io/ply_header.h"
#include "io/scan_io.h"

namespace ringcal {

namespace fs = std::filesystem;

namespace {

size_t FieldSize(uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8:
      return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16:
      return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32:
      return 4;
    case pcl::PCLPointField::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

// Reads one value of any PCL field type as double.
double ReadValue(const uint8_t* p, uint8_t datatype) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return static_cast<double>(v);
  };
  switch (datatype) {
    case pcl::PCLPointField::INT8:
      return get(int8_t{});
    case pcl::PCLPointField::UINT8:
      return get(uint8_t{});
    case pcl::PCLPointField::INT16:
      return get(int16_t{});
    case pcl::PCLPointField::UINT16:
      return get(uint16_t{});
    case pcl::PCLPointField::INT32:
      return get(int32_t{});
    case pcl::PCLPointField::UINT32:
      return get(uint32_t{});
    case pcl::PCLPointField::FLOAT32:
      return get(float{});
    case pcl::PCLPointField::FLOAT64:
      return get(double{});
    default:
      return NAN;
  }
}

const pcl::PCLPointField* FindField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

// The header read here, before PCL's reader sees the file: PCL allocates the body the header
// claims (WIDTH x HEIGHT x the point's bytes) before any check, so a few hundred bytes claiming
// 300 million points cost it 10 GB. What the body can hold bounds the claim: an ASCII value takes
// two bytes at least (a digit and a separator), a binary point its bytes, and LZF (binary_
// compressed) expands a 3-byte back-reference to 264 bytes at most.
constexpr size_t kMaxLzfExpansion = 88;  // 264 / 3

Status CheckPcdClaim(const fs::path& path) {
  const std::string head = ReadFileHead(path, kMaxCloudHeaderBytes);
  std::istringstream in(head);
  std::string line;
  size_t read = 0, width = 0, height = 1;
  std::vector<size_t> sizes, counts;
  std::string data;
  while (std::getline(in, line) && !in.eof()) {  // a whole line (the last one may be cut short)
    read += line.size() + 1;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "SIZE" || key == "COUNT") {
      std::vector<size_t>& numbers = key == "SIZE" ? sizes : counts;
      numbers.clear();
      // Every word a whole number up to 2^20: one that overflows would stop a stream read
      // silently here, and PCL would take it as 4294967295 bytes a value.
      for (std::string word; words >> word;) {
        if (word.size() > 7 || word.find_first_not_of("0123456789") != std::string::npos ||
            std::stoul(word) == 0 || std::stoul(word) > (1u << 20))
          return Status::Error(
              StatusCode::kMalformed,
              "not a readable PCD file (bad " + key + " '" + ShownText(word) + "' in the header)");
        numbers.push_back(std::stoul(word));
      }
    } else if (key == "WIDTH" || key == "HEIGHT") {
      long long v = -1;
      words >> v;
      if (v < 0 || v > (1LL << 40))
        return Status::Error(StatusCode::kMalformed,
                             "not a readable PCD file (bad " + key + " in the header)");
      (key == "WIDTH" ? width : height) = static_cast<size_t>(v);
    } else if (key == "DATA") {
      words >> data;
      break;
    }
  }
  // A header that fills the megabyte read is too long; one that stops short, cut short.
  if (data.empty())
    return Status::Error(
        head.size() >= kMaxCloudHeaderBytes ? StatusCode::kTooLarge : StatusCode::kMalformed,
        "not a readable PCD file (no DATA line in its first megabyte)");
  size_t values = 0, point_bytes = 0;  // per point; COUNT is 1 a field where absent
  for (size_t i = 0; i < sizes.size(); ++i) {
    const size_t count = i < counts.size() ? counts[i] : 1;
    values += count;
    point_bytes += sizes[i] * count;
  }
  std::error_code ec;
  const size_t size = static_cast<size_t>(fs::file_size(path, ec));
  const size_t body = size > read ? size - read : 0;
  const double points = static_cast<double>(width) * static_cast<double>(height);
  double room = 0;  // the most points the body can hold
  if (data == "ascii") {
    room = (static_cast<double>(body) + 1) / (kMinAsciiValueBytes * std::max<size_t>(1, values));
  } else if (data == "binary") {
    room = static_cast<double>(body) / std::max<size_t>(1, point_bytes);
  } else if (data == "binary_compressed") {
    room = static_cast<double>(body) * kMaxLzfExpansion / std::max<size_t>(1, point_bytes);
    // The body opens with its compressed and uncompressed sizes; PCL allocates the second.
    uint32_t sizes_of_body[2] = {0, 0};
    if (read + sizeof(sizes_of_body) > head.size())
      return Status::Error(StatusCode::kMalformed,
                           "truncated: no compressed body after the header");
    std::memcpy(sizes_of_body, head.data() + read, sizeof(sizes_of_body));
    if (sizes_of_body[0] > body - sizeof(sizes_of_body) ||
        static_cast<double>(sizes_of_body[1]) != static_cast<double>(width) * height * point_bytes)
      return Status::Error(StatusCode::kInconsistent,
                           "the compressed body's sizes (" + std::to_string(sizes_of_body[0]) +
                               " bytes, " + std::to_string(sizes_of_body[1]) +
                               " uncompressed) do not match the file and its " +
                               "header (a damaged or hostile file)");
  } else {
    return Status::Error(
        StatusCode::kUnsupported,
        "not a readable PCD file (DATA '" + data + "' is not ascii, binary or binary_compressed)");
  }
  if (points > room)
    return Status::Error(StatusCode::kInconsistent,
                         "the header says " + std::to_string(static_cast<long long>(points)) +
                             " points, more than its " + std::to_string(body) + " bytes of " +
                             data + " data can hold (a damaged or hostile file)");
  return Status::Ok();
}

// Checks the header of a PCD against the file size before PCL maps the body, and that an ASCII
// body has as many points as the header says.
Status CheckPcdBody(const fs::path& path) {
  if (Status claim = CheckPcdClaim(path); !claim.ok()) return claim;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, type = 0;
  unsigned int data_idx = 0;
  pcl::PCDReader reader;
  if (reader.readHeader(path.string(), header, origin, orientation, version, type, data_idx) < 0)
    return Status::Error(StatusCode::kMalformed, "not a readable PCD file (bad or missing header)");
  if (header.fields.empty())
    return Status::Error(StatusCode::kMalformed,
                         "not a readable PCD file (no FIELDS in the header)");
  const size_t points = static_cast<size_t>(header.width) * header.height;
  if (points == 0) return Status::Error(StatusCode::kBadValue, "the scan is empty (0 points)");
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (type == 0) {  // ascii: count the non-empty lines after the header
    std::ifstream in(path);
    in.seekg(data_idx);
    size_t lines = 0;
    std::string line;
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos) ++lines;
    if (lines != points)
      return Status::Error(StatusCode::kInconsistent, "the header says " + std::to_string(points) +
                                                          " points but the file holds " +
                                                          std::to_string(lines));
  } else if (type == 1) {  // binary: the body must hold points * point_step bytes
    const size_t need = data_idx + points * header.point_step;
    if (size < need)
      return Status::Error(StatusCode::kMalformed,
                           "truncated: the header says " + std::to_string(points) + " points (" +
                               std::to_string(need) + " bytes) but the file has " +
                               std::to_string(size) + " bytes");
  } else {  // binary_compressed: two uint32 sizes, then the compressed bytes
    if (size < data_idx + 8)
      return Status::Error(StatusCode::kMalformed,
                           "truncated: no compressed body after the header");
    // As PCL itself read the header (a file without WIDTH takes its POINTS): PCL trusts the
    // uncompressed size and copies the points out of it, so it must be exactly theirs.
    uint32_t sizes[2] = {0, 0};
    std::ifstream in(path, std::ios::binary);
    in.seekg(data_idx);
    in.read(reinterpret_cast<char*>(sizes), sizeof(sizes));
    if (!in || sizes[1] == 0 ||
        static_cast<double>(sizes[1]) != static_cast<double>(points) * header.point_step ||
        sizes[0] > size - data_idx - 8)
      return Status::Error(StatusCode::kInconsistent,
                           "the compressed body's sizes (" + std::to_string(sizes[0]) + " bytes, " +
                               std::to_string(sizes[1]) +
                               " uncompressed) do not match the file and its header " +
                               "(a damaged or hostile file)");
  }
  return Status::Ok();
}

StatusOr<Scan> Extract(const pcl::PCLPointCloud2& cloud, const fs::path& path) {
  auto error = [&](StatusCode code, const std::string& reason) {
    return Status::Error(code, FileError(path, reason));
  };
  const size_t n = static_cast<size_t>(cloud.width) * cloud.height;
  if (n == 0) return error(StatusCode::kBadValue, "the scan is empty (0 points)");
  if (cloud.point_step == 0 || cloud.data.size() < n * cloud.point_step)
    return error(StatusCode::kInconsistent, "the point data is shorter than the header says (" +
                                                std::to_string(n) + " points)");
  const pcl::PCLPointField* xyz[3] = {FindField(cloud, "x"), FindField(cloud, "y"),
                                      FindField(cloud, "z")};
  if (!xyz[0] || !xyz[1] || !xyz[2])
    return error(StatusCode::kNotFound, "the scan has no x, y, z fields");
  const pcl::PCLPointField* intensity = FindField(cloud, "intensity");
  if (!intensity) intensity = FindField(cloud, "reflectance");
  const pcl::PCLPointField* layer = nullptr;
  for (const std::string& name : LayerFieldNames())
    if (!layer) layer = FindField(cloud, name);
  for (const pcl::PCLPointField* f : {xyz[0], xyz[1], xyz[2], intensity, layer}) {
    if (!f) continue;
    if (FieldSize(f->datatype) == 0 || f->offset + FieldSize(f->datatype) > cloud.point_step)
      return error(
          FieldSize(f->datatype) == 0 ? StatusCode::kUnsupported : StatusCode::kInconsistent,
          "field '" + f->name + "' has an unknown type or lies outside the point record");
  }

  Scan scan;
  scan.has_intensity = intensity != nullptr;
  scan.has_layer = layer != nullptr;
  scan.points.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* rec = cloud.data.data() + i * cloud.point_step;
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = ReadValue(rec + xyz[k]->offset, xyz[k]->datatype);
    if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2])) {
      ++scan.skipped_nan;
      continue;
    }
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      return error(StatusCode::kBadValue,
                   "point " + std::to_string(i) + " has an infinite coordinate");
    for (double c : v)
      if (std::abs(c) > kMaxScanCoordinateM)
        return error(StatusCode::kBadValue, "point " + std::to_string(i) + " has a coordinate of " +
                                                std::to_string(c) + " m, beyond any lidar's range");
    ScanPoint p;
    p.x = static_cast<float>(v[0]);
    p.y = static_cast<float>(v[1]);
    p.z = static_cast<float>(v[2]);
    if (intensity) {
      const double value = ReadValue(rec + intensity->offset, intensity->datatype);
      p.intensity = std::isfinite(value) ? static_cast<float>(value) : 0.0f;
    }
    if (layer) {
      const double value = ReadValue(rec + layer->offset, layer->datatype);
      if (!std::isfinite(value) || value < 0 || value >= kMaxLidarLayers ||
          value != std::floor(value))
        return error(StatusCode::kBadValue, "point " + std::to_string(i) + " has layer index " +
                                                std::to_string(value) +
                                                "; layers are whole numbers from 0 to " +
                                                std::to_string(kMaxLidarLayers - 1));
      p.layer = static_cast<int>(value);
    }
    scan.points.push_back(p);
  }
  if (scan.points.empty())
    return error(StatusCode::kBadValue, "no finite point in the scan (all NaN)");
  return scan;
}

}  // namespace

StatusOr<Scan> ReadPclScan(const fs::path& path, bool ply) {
  if (Status regular = CheckRegularFile(path); !regular.ok()) return regular;
  std::error_code ec;
  if (fs::file_size(path, ec) == 0)
    return Status::Error(StatusCode::kMalformed, FileError(path, "the file is empty"));
  QuietThirdPartyLogging();  // PCL's reasons on stderr; ringcal names the file instead
  pcl::PCLPointCloud2 cloud;
  try {
    if (ply) {
      const Status bad = CheckPlyClaim(path);
      if (!bad.ok()) return Status::Error(bad.code(), FileError(path, bad.message()));
      pcl::PLYReader reader;
      if (reader.read(path.string(), cloud) < 0)
        return Status::Error(StatusCode::kMalformed,
                             FileError(path, "not a readable PLY file (PCL's reader failed)"));
    } else {
      const Status bad = CheckPcdBody(path);
      if (!bad.ok()) return Status::Error(bad.code(), FileError(path, bad.message()));
      pcl::PCDReader reader;
      if (reader.read(path.string(), cloud) < 0)
        return Status::Error(StatusCode::kMalformed,
                             FileError(path, "corrupt PCD body (PCL's reader failed)"));
    }
  } catch (const std::exception& e) {
    return Status::Error(StatusCode::kMalformed,
                         FileError(path, std::string("PCL cannot read the scan: ") + e.what()));
  }
  return Extract(cloud, path);
}

Status WriteScanPcd(const Scan& scan, const fs::path& path, PcdEncoding encoding) {
  pcl::PCLPointCloud2 cloud;
  cloud.width = static_cast<uint32_t>(scan.points.size());
  cloud.height = 1;
  cloud.is_dense = true;
  const char* names[] = {"x", "y", "z", "intensity"};
  for (uint32_t k = 0; k < 4; ++k) {
    pcl::PCLPointField f;
    f.name = names[k];
    f.offset = 4 * k;
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  // The layer field only when the scan has layers: a ring of 0 for every point would say it has
  // one.
  if (scan.has_layer) {
    pcl::PCLPointField ring;
    ring.name = "ring";
    ring.offset = 16;
    ring.datatype = pcl::PCLPointField::UINT16;
    ring.count = 1;
    cloud.fields.push_back(ring);
  }
  cloud.point_step = scan.has_layer ? 18 : 16;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(static_cast<size_t>(cloud.row_step));
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const ScanPoint& p = scan.points[i];
    uint8_t* rec = cloud.data.data() + i * cloud.point_step;
    const float v[4] = {p.x, p.y, p.z, p.intensity};
    std::memcpy(rec, v, sizeof(v));
    if (!scan.has_layer) continue;
    const uint16_t r = static_cast<uint16_t>(p.layer < 0 ? 0 : p.layer);
    std::memcpy(rec + 16, &r, sizeof(r));
  }

  QuietThirdPartyLogging();
  StagedFiles file;  // PCL writes only to files: its file is the temporary, renamed when whole
  const Status written = file.AddWritten(path, [&](const fs::path& tmp) {
    pcl::PCDWriter writer;
    int rc = -1;
    try {
      switch (encoding) {
        case PcdEncoding::kAscii:
          rc = writer.writeASCII(tmp.string(), cloud, Eigen::Vector4f::Zero(),
                                 Eigen::Quaternionf::Identity(), 9);
          break;
        case PcdEncoding::kBinary:
          rc = writer.writeBinary(tmp.string(), cloud);
          break;
        case PcdEncoding::kBinaryCompressed:
          rc = writer.writeBinaryCompressed(tmp.string(), cloud);
          break;
      }
    } catch (const std::exception&) {
      rc = -1;
    }
    return rc < 0 ? Status::Error(StatusCode::kWriteFailed,
                                  FileError(path, "PCL cannot write the scan"))
                  : Status::Ok();
  });
  if (!written.ok()) return written;
  return file.Commit();
}

}  // namespace ringcal
