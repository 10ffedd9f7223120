// Opening a folder without a manifest: images and scans paired by file-name stem.
#include <algorithm>
#include <map>
#include <set>

#include "common/files.h"
#include "common/input_limits.h"
#include "io/dataset.h"

namespace ringcal {

namespace fs = std::filesystem;

namespace {
const std::set<std::string> kImageExtensions = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"};
const std::set<std::string> kScanExtensions = {".pcd", ".ply", ".bin"};
}  // namespace

StatusOr<Dataset> PairDatasetByStem(const fs::path& folder, std::vector<std::string>* warnings) {
  std::vector<std::string> local;
  if (!warnings) warnings = &local;
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return Status::Error(fs::exists(folder, ec) ? StatusCode::kNotAFile : StatusCode::kNotFound,
                         FileError(folder, "is not a folder"));

  std::map<std::string, std::string> images;  // stem -> file name
  std::vector<std::string> scans;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    const std::string ext = LowerExtension(entry.path());
    const std::string name = entry.path().filename().string();
    if (kImageExtensions.count(ext)) {
      const std::string stem = entry.path().stem().string();
      if (images.count(stem))
        warnings->push_back(FileError(folder / name, "a second image for '" + stem + "', ignored"));
      else
        images[stem] = name;
    } else if (kScanExtensions.count(ext)) {
      scans.push_back(name);
    }
  }
  if (ec)
    return Status::Error(StatusCode::kUnreadable,
                         FileError(folder, "cannot list the folder: " + ec.message()));
  std::sort(scans.begin(), scans.end());

  Dataset d;
  d.root = folder;
  warnings->push_back(FileError(folder, "no " + std::string(kManifestName) +
                                            "; poses paired by file name, " +
                                            DefaultRingRadiiText() + " assumed"));
  std::set<std::string> used_scans;
  for (const auto& [stem, image] : images) {
    std::string why;
    if (!IsValidPoseId(stem, &why)) {
      warnings->push_back(FileError(folder / image, "left out: " + why));
      continue;
    }
    PoseEntry pose;
    pose.id = stem;
    pose.image = image;
    for (const std::string& scan : scans) {
      const std::string scan_stem = fs::path(scan).stem().string();
      if (scan_stem == stem || scan_stem.rfind(stem + "_", 0) == 0) {
        // NAME_* also matches a longer image stem (NAME_2.png): leave those to that image.
        if (scan_stem != stem && images.count(scan_stem)) continue;
        pose.scans.push_back(scan);
        used_scans.insert(scan);
      }
    }
    if (pose.scans.empty()) {
      warnings->push_back(FileError(folder / image, "no scan named like this image, skipped"));
      continue;
    }
    d.poses.push_back(std::move(pose));
  }
  for (const std::string& scan : scans)
    if (!used_scans.count(scan))
      warnings->push_back(FileError(folder / scan, "no image named like this scan, skipped"));
  if (d.poses.size() > static_cast<size_t>(kMaxPoses))
    return Status::Error(StatusCode::kTooLarge,
                         FileError(folder, "pairs " + std::to_string(d.poses.size()) +
                                               " images with scans; ringcal reads at most " +
                                               std::to_string(kMaxPoses) + " poses"));
  if (d.poses.empty())
    return Status::Error(
        StatusCode::kNotFound,
        FileError(
            folder,
            "no dataset.yaml and no image/scan pairs (NAME.png with NAME.pcd or NAME_*.pcd)"));
  return d;
}

}  // namespace ringcal
