// The workbench's session file (`.ringcal`, JSON, format ringcal-session/1): the dataset (path
// relative to the session file), the operator's accept/reject flags with reasons, each pose's
// regions of interest in its image and its scans (over the dataset's own), the
// parameters of the workbench's Parameters panel (camera model, principal point, detection and
// solver options) and the last result with its summary. Written atomically.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "common/status.h"
#include "domain/result.h"
#include "extrinsic/calibrate.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

inline constexpr const char* kSessionFormat = "ringcal-session/1";

struct SessionFile {
  // Absolute once read: relative to the session file as written, else where it was when saved
  // (the file moved without its dataset), else the first of these though it is not there.
  std::filesystem::path dataset;
  std::map<std::string, std::string> rejected;  // pose id -> reason
  // Pose id -> its region of interest; nullopt: the whole image, whatever the dataset says. A
  // pose not listed keeps the dataset's.
  std::map<std::string, std::optional<ImageRoi>> image_rois;
  // Likewise each pose's box in the lidar frame; nullopt: the dataset's lidar.roi, if any.
  std::map<std::string, std::optional<LidarBox>> lidar_rois;
  SessionOptions options;  // camera_model unset: the dataset's own (given with a file)
  std::optional<CalibrationResult> result;
  // The solver's summary of that result (verdicts, leave-one-out shifts, warnings); absent from
  // files written before it was kept, then each pose's residual is all there is.
  std::optional<extrinsic::CalibrateSummary> summary;
};

Status WriteSessionFile(const SessionFile& session, const std::filesystem::path& path);
StatusOr<SessionFile> ReadSessionFile(const std::filesystem::path& path);

// The file's regions of interest put on the dataset's poses, before its session is made (what
// `OpenSessionFile` and the workbench's opening of a session share). A region of a pose the
// dataset does not have is told in *warnings.
void PutSessionRegions(const std::map<std::string, std::optional<ImageRoi>>& image_rois,
                       const std::map<std::string, std::optional<LidarBox>>& lidar_rois,
                       Dataset* dataset, std::vector<std::string>* warnings);

// The operator's rejections of a file on a session; a pose the dataset does not have is told in
// *warnings.
void RejectAsSaved(const std::map<std::string, std::string>& rejected, Session* session,
                   std::vector<std::string>* warnings);

// The solver's summary of the file's result: as saved, or, for a file from before it was kept,
// rebuilt from each pose's outcome (verdict, residual) and the result's transform. None without a
// result.
std::optional<extrinsic::CalibrateSummary> SavedSummary(const SessionFile& file);

// The session a file holds, as the workbench left it: its dataset opened with `options` (the
// file's, or those with the caller's changes), the operator's rejections and each pose's regions
// applied. A pose the file names that the dataset no longer has is told in *warnings.
StatusOr<Session> OpenSessionFile(const SessionFile& file,
                                  const std::filesystem::path& intrinsics_file,
                                  const SessionOptions& options,
                                  std::vector<std::string>* warnings);

}  // namespace ringcal::pipeline
