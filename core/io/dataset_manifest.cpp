// Reading and writing `dataset.yaml`.
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "common/files.h"
#include "common/input_limits.h"
#include "io/dataset.h"
#include "io/target_yaml.h"
#include "io/yaml_util.h"

namespace ringcal {

namespace fs = std::filesystem;

std::vector<fs::path> Dataset::Files() const {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::exists(root / kManifestName, ec)) files.push_back(root / kManifestName);
  if (!camera.intrinsics.empty()) files.push_back(Resolve(camera.intrinsics));
  for (const PoseEntry& p : poses) {
    files.push_back(Resolve(p.image));
    for (const std::string& scan : p.scans) files.push_back(Resolve(scan));
  }
  return files;
}

namespace {

// `{min: [x, y, z], max: [x, y, z]}`; the reason in *why otherwise.
std::optional<LidarBox> ParseLidarBox(const YAML::Node& node, const std::string& where,
                                      std::string* why) {
  const std::string shape = where + " should be {min: [x, y, z], max: [x, y, z]} in metres";
  std::vector<double> corners[2];
  const char* keys[2] = {"min", "max"};
  for (int c = 0; c < 2; ++c) {
    const YAML::Node v = node.IsMap() ? node[keys[c]] : YAML::Node();
    for (size_t i = 0; v.IsDefined() && v.IsSequence() && i < v.size(); ++i) {
      std::string err;
      const auto x = yaml::Get<double>(v[i], where + "." + keys[c], "a number", &err);
      if (!err.empty() || !x) {
        *why = shape;
        return std::nullopt;
      }
      corners[c].push_back(*x);
    }
  }
  LidarBox box;
  if (!ParseLidarBox(corners[0], corners[1], &box, why)) {
    *why = where + " " + *why;
    return std::nullopt;
  }
  return box;
}

void EmitLidarBox(YAML::Emitter& out, const char* key, const LidarBox& box) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value << YAML::Flow
      << std::vector<double>(box.min.begin(), box.min.end());
  out << YAML::Key << "max" << YAML::Value << YAML::Flow
      << std::vector<double>(box.max.begin(), box.max.end());
  out << YAML::EndMap;
}

// Checks that `relative` names an existing file inside `root`; returns the reason otherwise.
// With `missing` set, a path that is inside but names nothing is not refused: *missing says so.
Status CheckInside(const fs::path& root, const std::string& relative,
                   std::string* missing = nullptr) {
  if (relative.empty()) return Status::Error(StatusCode::kBadValue, "an empty path");
  const fs::path rel(relative);
  if (rel.is_absolute())
    return Status::Error(StatusCode::kBadValue,
                         "'" + relative + "' is an absolute path; paths must be relative");
  std::error_code ec;
  const fs::path full = fs::weakly_canonical(root / rel, ec);
  const fs::path base = fs::weakly_canonical(root, ec);
  auto [b, f] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
  if (b != base.end())
    return Status::Error(StatusCode::kBadValue,
                         "'" + relative + "' points outside the dataset folder");
  if (!fs::exists(full, ec)) {
    if (!missing) return Status::Error(StatusCode::kNotFound, "'" + relative + "' does not exist");
    *missing = "'" + relative + "' does not exist";
    return Status::Ok();
  }
  if (fs::is_directory(full, ec))
    return Status::Error(StatusCode::kNotAFile, "'" + relative + "' is a folder, not a file");
  return Status::Ok();
}

StatusOr<Dataset> ParseManifest(const YAML::Node& doc, const fs::path& manifest,
                                std::vector<std::string>* warnings) {
  auto error = [&](StatusCode code, const std::string& reason) {
    return Status::Error(code, FileError(manifest, reason));
  };
  if (!doc.IsMap())
    return error(StatusCode::kMalformed, "the manifest is not a YAML mapping of keys");
  std::string err;
  const auto format = yaml::Get<std::string>(doc["format"], "format", "a string", &err);
  if (!format)
    return error(StatusCode::kNotFound,
                 "key 'format' is missing (expected '" + std::string(kDatasetFormat) + "')");
  if (*format != kDatasetFormat)
    return error(StatusCode::kUnsupported,
                 "format is '" + *format + "', this ringcal reads '" + kDatasetFormat + "'");
  yaml::WarnUnknownKeys(doc, {"format", "target", "camera", "lidar", "poses"}, "", warnings);

  Dataset d;
  d.root = manifest.parent_path().empty() ? fs::path(".") : manifest.parent_path();

  const YAML::Node target = doc["target"];
  if (target.IsDefined() && !target.IsNull()) {
    std::string why;
    StatusCode code = StatusCode::kBadValue;
    if (!ParseTarget(target, &d.target, warnings, &why, &code)) return error(code, why);
  } else {
    warnings->push_back("no 'target' given; assuming " + DefaultRingRadiiText());
  }
  std::string why;
  if (!d.target.Check(&why)) return error(StatusCode::kBadValue, why);

  const YAML::Node camera = doc["camera"];
  if (camera.IsDefined() && !camera.IsNull()) {
    if (!camera.IsMap()) return error(StatusCode::kBadValue, "key 'camera' should be a mapping");
    yaml::WarnUnknownKeys(camera, {"intrinsics", "image_width", "image_height"}, "camera.",
                          warnings);
    if (auto v = yaml::Get<std::string>(camera["intrinsics"], "camera.intrinsics", "a path", &err))
      d.camera.intrinsics = *v;
    const char* px = "a whole number of pixels";
    d.camera.image_width = yaml::Get<int>(camera["image_width"], "camera.image_width", px, &err);
    d.camera.image_height = yaml::Get<int>(camera["image_height"], "camera.image_height", px, &err);
    if (!err.empty()) return error(StatusCode::kBadValue, err);
    for (const auto& side : {d.camera.image_width, d.camera.image_height})
      if (side && *side <= 0)
        return error(StatusCode::kBadValue, "camera image size must be positive");
    if (!d.camera.intrinsics.empty()) {
      const Status bad = CheckInside(d.root, d.camera.intrinsics);
      if (!bad.ok()) return error(bad.code(), "camera intrinsics: " + bad.message());
    }
  }

  const YAML::Node lidar = doc["lidar"];
  if (lidar.IsDefined() && !lidar.IsNull()) {
    if (!lidar.IsMap()) return error(StatusCode::kBadValue, "key 'lidar' should be a mapping");
    yaml::WarnUnknownKeys(lidar, {"layers", "roi"}, "lidar.", warnings);
    d.lidar.layers = yaml::Get<int>(lidar["layers"], "lidar.layers", "a whole number", &err);
    if (!err.empty()) return error(StatusCode::kBadValue, err);
    if (lidar["roi"].IsDefined() && !lidar["roi"].IsNull()) {
      d.lidar.roi = ParseLidarBox(lidar["roi"], "lidar.roi", &err);
      if (!d.lidar.roi) return error(StatusCode::kBadValue, err);
    }
    if (d.lidar.layers && (*d.lidar.layers <= 0 || *d.lidar.layers > kMaxLidarLayers))
      return error(StatusCode::kBadValue,
                   "lidar.layers must be 1 to " + std::to_string(kMaxLidarLayers));
  }

  const YAML::Node poses = doc["poses"];
  if (!poses.IsDefined() || poses.IsNull())
    return error(StatusCode::kNotFound, "key 'poses' is missing");
  if (!poses.IsSequence())
    return error(StatusCode::kBadValue, "key 'poses' should be a list of poses");
  if (poses.size() == 0) return error(StatusCode::kBadValue, "the list 'poses' is empty");
  if (poses.size() > static_cast<size_t>(kMaxPoses))
    return error(StatusCode::kTooLarge, "the list 'poses' holds " + std::to_string(poses.size()) +
                                            " poses; ringcal reads at most " +
                                            std::to_string(kMaxPoses));
  std::set<std::string> ids;
  for (size_t i = 0; i < poses.size(); ++i) {
    const YAML::Node p = poses[i];
    const std::string at = "poses[" + std::to_string(i) + "]";
    if (!p.IsMap())
      return error(StatusCode::kBadValue, at + " should be a mapping with id, image and scans");
    yaml::WarnUnknownKeys(p, {"id", "image", "scans", "image_roi", "lidar_roi"}, at + ".",
                          warnings);
    PoseEntry e;
    auto id = yaml::Get<std::string>(p["id"], at + ".id", "a string", &err);
    if (!err.empty()) return error(StatusCode::kBadValue, err);
    if (!id || id->empty()) return error(StatusCode::kNotFound, at + " has no 'id'");
    if (!IsValidPoseId(*id, &why)) return error(StatusCode::kBadValue, at + ".id: " + why);
    e.id = *id;
    const std::string pose = "pose '" + e.id + "'";
    if (!ids.insert(e.id).second)
      return error(StatusCode::kInconsistent, pose + ": the id is used twice");
    auto image = yaml::Get<std::string>(p["image"], at + ".image", "a path", &err);
    if (!err.empty()) return error(StatusCode::kBadValue, pose + ": " + err);
    if (!image) return error(StatusCode::kNotFound, pose + " has no 'image'");
    e.image = *image;
    const YAML::Node scans = p["scans"];
    if (!scans.IsDefined() || scans.IsNull())
      return error(StatusCode::kNotFound, pose + " has no 'scans'");
    if (scans.IsScalar()) {
      e.scans.push_back(scans.Scalar());
    } else if (scans.IsSequence()) {
      for (size_t k = 0; k < scans.size(); ++k) {
        auto s = yaml::Get<std::string>(scans[k], at + ".scans", "a list of paths", &err);
        if (!err.empty()) return error(StatusCode::kBadValue, pose + ": " + err);
        if (s) e.scans.push_back(*s);
      }
    } else {
      return error(StatusCode::kBadValue, pose + ": 'scans' should be a list of paths");
    }
    if (e.scans.empty()) return error(StatusCode::kBadValue, pose + ": the list 'scans' is empty");
    const YAML::Node roi = p["image_roi"];
    if (roi.IsDefined() && !roi.IsNull()) {
      std::vector<double> v;
      for (size_t k = 0; roi.IsSequence() && k < roi.size(); ++k) {
        auto x = yaml::Get<double>(roi[k], at + ".image_roi", "a number", &err);
        if (!err.empty()) return error(StatusCode::kBadValue, pose + ": " + err);
        v.push_back(x.value_or(-1));
      }
      ImageRoi r;
      if (!ParseImageRoi(v, &r, &why))
        return error(StatusCode::kBadValue, pose + ": image_roi " + why);
      e.image_roi = r;
    }
    if (p["lidar_roi"].IsDefined() && !p["lidar_roi"].IsNull()) {
      e.lidar_roi = ParseLidarBox(p["lidar_roi"], "lidar_roi", &err);
      if (!e.lidar_roi) return error(StatusCode::kBadValue, pose + ": " + err);
    }
    // A pose's file that is not there fails that pose when it is detected, not the dataset.
    std::string missing;
    Status bad = CheckInside(d.root, e.image, &missing);
    if (!bad.ok()) return error(bad.code(), pose + " image: " + bad.message());
    if (!missing.empty()) warnings->push_back(pose + " image: " + missing);
    for (const std::string& s : e.scans) {
      missing.clear();
      bad = CheckInside(d.root, s, &missing);
      if (!bad.ok()) return error(bad.code(), pose + " scan: " + bad.message());
      if (!missing.empty()) warnings->push_back(pose + " scan: " + missing);
    }
    d.poses.push_back(std::move(e));
  }
  return d;
}

}  // namespace

StatusOr<Dataset> ReadDatasetManifest(const fs::path& manifest_or_folder,
                                      std::vector<std::string>* warnings) {
  std::vector<std::string> local;
  if (!warnings) warnings = &local;
  std::error_code ec;
  const fs::path manifest = fs::is_directory(manifest_or_folder, ec)
                                ? manifest_or_folder / kManifestName
                                : manifest_or_folder;
  auto bytes = ReadFileBytes(manifest);
  if (!bytes) return bytes.status();
  std::string err;
  StatusCode code = StatusCode::kMalformed;
  const YAML::Node doc = yaml::Parse(*bytes, &err, &code);
  if (!err.empty()) return Status::Error(code, FileError(manifest, err));
  const size_t first_warning = warnings->size();
  auto dataset = ParseManifest(doc, manifest, warnings);
  for (size_t i = first_warning; i < warnings->size(); ++i)
    (*warnings)[i] = FileError(manifest, (*warnings)[i]);
  return dataset;
}

Status WriteDatasetManifest(const Dataset& d, const fs::path& manifest_path) {
  YAML::Emitter out;
  out.SetDoublePrecision(15);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kDatasetFormat;
  out << YAML::Key << "target" << YAML::Value;
  EmitTarget(out, d.target);
  if (!d.camera.intrinsics.empty() || d.camera.image_width || d.camera.image_height) {
    out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
    if (!d.camera.intrinsics.empty())
      out << YAML::Key << "intrinsics" << YAML::Value << d.camera.intrinsics;
    if (d.camera.image_width)
      out << YAML::Key << "image_width" << YAML::Value << *d.camera.image_width;
    if (d.camera.image_height)
      out << YAML::Key << "image_height" << YAML::Value << *d.camera.image_height;
    out << YAML::EndMap;
  }
  if (d.lidar.layers || d.lidar.roi) {
    out << YAML::Key << "lidar" << YAML::Value << YAML::BeginMap;
    if (d.lidar.layers) out << YAML::Key << "layers" << YAML::Value << *d.lidar.layers;
    if (d.lidar.roi) EmitLidarBox(out, "roi", *d.lidar.roi);
    out << YAML::EndMap;
  }
  out << YAML::Key << "poses" << YAML::Value << YAML::BeginSeq;
  for (const PoseEntry& p : d.poses) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << p.id;
    out << YAML::Key << "image" << YAML::Value << p.image;
    out << YAML::Key << "scans" << YAML::Value << YAML::Flow << p.scans;
    if (p.image_roi)
      out << YAML::Key << "image_roi" << YAML::Value << YAML::Flow
          << std::vector<int>{p.image_roi->x, p.image_roi->y, p.image_roi->width,
                              p.image_roi->height};
    if (p.lidar_roi) EmitLidarBox(out, "lidar_roi", *p.lidar_roi);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (!out.good())
    return Status::Error(StatusCode::kWriteFailed, FileError(manifest_path, out.GetLastError()));
  return WriteFileAtomically(manifest_path, std::string(out.c_str()) + "\n");
}

StatusOr<Dataset> OpenDataset(const fs::path& path, std::vector<std::string>* warnings) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    return Status::Error(StatusCode::kNotFound, FileError(path, "does not exist"));
  if (fs::is_directory(path, ec) && !fs::exists(path / kManifestName, ec))
    return PairDatasetByStem(path, warnings);
  return ReadDatasetManifest(path, warnings);
}

}  // namespace ringcal
