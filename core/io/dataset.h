// The dataset: a folder with a manifest `dataset.yaml` (format ringcal-dataset/1, see
// docs/formats.md), or a folder of images and scans paired by file-name stem.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "common/status.h"
#include "domain/dataset.h"

namespace ringcal {

inline constexpr const char* kDatasetFormat = "ringcal-dataset/1";
inline constexpr const char* kManifestName = "dataset.yaml";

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
