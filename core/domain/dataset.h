// The dataset as ringcal holds it: the target, the camera and lidar specs, and the poses, each an
// image and its scans with their optional regions of interest. Reading and writing it is
// io/dataset.h's (the manifest `dataset.yaml`, or a folder paired by file-name stem).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "domain/target.h"

namespace ringcal {

struct CameraSpec {
  std::string intrinsics;  // path relative to the dataset folder; empty = estimate from the target
  std::optional<int> image_width;
  std::optional<int> image_height;
};

// A box in the lidar frame (the scans' frame, metres), edges along its axes: the lidar looks for
// the board only among the points inside, for a scene with other boards or holed walls.
struct LidarBox {
  std::array<double, 3> min{}, max{};
  // Whether (x, y, z) lies inside, its faces included.
  bool Contains(double x, double y, double z) const {
    return x >= min[0] && x <= max[0] && y >= min[1] && y <= max[1] && z >= min[2] && z <= max[2];
  }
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
  // Every file the dataset names, and its manifest where it has one: what no output may replace
  // (defined beside the manifest's reader, io/dataset_manifest.cpp, which knows its name).
  std::vector<std::filesystem::path> Files() const;
  // The box the lidar looks in for `pose`: its own, else the dataset's (nullopt: everywhere).
  const std::optional<LidarBox>& LidarRoiOf(const PoseEntry& pose) const {
    return pose.lidar_roi ? pose.lidar_roi : lidar.roi;
  }
};

}  // namespace ringcal
