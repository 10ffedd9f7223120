// The dataset: a folder with a manifest `dataset.yaml` (format ringcal-dataset/1, see
// docs/formats.md), or a folder of images and scans paired by file-name stem.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/status.h"
#include "domain/target.h"

namespace ringcal {

inline constexpr const char* kDatasetFormat = "ringcal-dataset/1";
inline constexpr const char* kManifestName = "dataset.yaml";

struct CameraSpec {
  std::string intrinsics;  // path relative to the dataset folder; empty = estimate from the target
  std::optional<int> image_width;
  std::optional<int> image_height;
};

// A box in the lidar frame (the scans' frame, metres), edges along its axes: the lidar looks for
// the board only among the points inside, for a scene with other boards or holed walls.
struct LidarBox {
  std::array<double, 3> min{}, max{};
  bool operator==(const LidarBox& o) const { return min == o.min && max == o.max; }
};

struct LidarSpec {
  std::optional<int> layers;    // hint only
  std::optional<LidarBox> roi;  // every pose's, unless the pose has its own
};

// A rectangle of a pose's image, in pixels (x, y: its top-left pixel): the camera looks for the
// ring only inside it, for a scene with more than one ring or with clutter like one.
struct ImageRoi {
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const ImageRoi& o) const {
    return x == o.x && y == o.y && width == o.width && height == o.height;
  }
  bool operator!=(const ImageRoi& o) const { return !(*this == o); }
};

// The one rule for pose ids, which name output files (`overlay` writes DIR/<id>.png): 1 to 64
// characters of A-Z a-z 0-9 . _ -, not starting with '.'. Sets *why when not.
bool IsValidPoseId(const std::string& id, std::string* why);

struct PoseEntry {
  std::string id;
  std::string image;               // relative to the dataset folder
  std::vector<std::string> scans;  // relative to the dataset folder; one or more
  std::optional<ImageRoi> image_roi;
  std::optional<LidarBox> lidar_roi;  // over the dataset's lidar.roi
};

// Reads `[x, y, width, height]` (whole pixels, x and y from 0, width and height from 1) into
// *roi; otherwise false with the reason in *why.
bool ParseImageRoi(const std::vector<double>& values, ImageRoi* roi, std::string* why);
// Reads a box's two corners (three finite numbers each, min below max on every axis) into *box;
// otherwise false with the reason in *why.
bool ParseLidarBox(const std::vector<double>& min, const std::vector<double>& max, LidarBox* box,
                   std::string* why);

struct Dataset {
  std::filesystem::path root;  // folder that relative paths are resolved against
  TargetSpec target;
  CameraSpec camera;
  LidarSpec lidar;
  std::vector<PoseEntry> poses;

  std::filesystem::path Resolve(const std::string& relative) const { return root / relative; }
  const PoseEntry* FindPose(const std::string& id) const;
  PoseEntry* FindPose(const std::string& id) {
    return const_cast<PoseEntry*>(static_cast<const Dataset*>(this)->FindPose(id));
  }
  // Every file the dataset names, and its manifest where it has one: what no output may replace.
  std::vector<std::filesystem::path> Files() const;
  // The box the lidar looks in for `pose`: its own, else the dataset's (nullopt: everywhere).
  const std::optional<LidarBox>& LidarRoiOf(const PoseEntry& pose) const {
    return pose.lidar_roi ? pose.lidar_roi : lidar.roi;
  }
};

// Reads `dataset.yaml` (a path to the manifest, or to the folder holding it). Checks the keys'
// types and values, that pose ids are unique, and that every referenced file exists inside the
// dataset folder. Unknown keys are appended to *warnings (never an error).
StatusOr<Dataset> ReadDatasetManifest(const std::filesystem::path& manifest_or_folder,
                                      std::vector<std::string>* warnings = nullptr);

// Writes the manifest atomically. Paths are written as they are held (relative).
Status WriteDatasetManifest(const Dataset& dataset, const std::filesystem::path& manifest_path);

// A folder without a manifest: pairs `NAME.<image>` with `NAME.<scan>` or `NAME_*.<scan>`
// (images: .png .jpg .jpeg .bmp .tif .tiff; scans: .pcd .ply .bin). Images without a scan and
// scans without an image are reported in *warnings. Target radii take their defaults (with a
// warning), since no manifest states them.
StatusOr<Dataset> PairDatasetByStem(const std::filesystem::path& folder,
                                    std::vector<std::string>* warnings = nullptr);

// What `ringcal` and the workbench call: a manifest file, a folder with a manifest, or a folder
// without one (paired by stem).
StatusOr<Dataset> OpenDataset(const std::filesystem::path& path,
                              std::vector<std::string>* warnings = nullptr);

}  // namespace ringcal
