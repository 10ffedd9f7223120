// Detecting the poses: each pose's image and scans read and both detectors run (DetectPose), on
// every core (Session::Detect), and the lidar's spot fitted over the ring poses once all are in.
#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "common/files.h"
#include "common/log.h"
#include "io/image_io.h"
#include "io/scan_io.h"
#include "lidar/lidar_spot.h"
#include "pipeline/board_pose.h"
#include "pipeline/session.h"

namespace ringcal::pipeline {

PoseState DetectPose(const Dataset& dataset, const PoseEntry& entry, const Intrinsics* k,
                     const SessionOptions& options) {
  PoseState state = PoseState::Named(entry.id);
  state.detected = true;
  try {
    // Each sensor goes as far as its own files allow: an unreadable image fails the camera side
    // only, an unreadable scan is left out of the pose's lidar side, which fails only when no
    // scan is left.
    auto image = ReadImage(dataset.Resolve(entry.image));
    std::vector<Scan> scans;
    for (const std::string& s : entry.scans) {
      auto scan = ReadScan(dataset.Resolve(s));
      if (scan)
        scans.push_back(std::move(*scan));
      else
        state.unread_scans.push_back(scan.message());
    }
    const std::string no_scan =
        state.unread_scans.empty()
            ? std::string()
            : (entry.scans.size() == 1 ? "" : "none of its scans can be read: ") +
                  state.unread_scans.front();
    if (!dataset.target.IsRing()) {
      // DetectBoardPose needs both; Session::FromDataset has made sure the intrinsics are given.
      if (!image) state.camera.Refuse(ReasonCode::kUnreadable, image.message());
      if (scans.empty()) state.lidar.Refuse(ReasonCode::kUnreadable, no_scan);
      if (image && !scans.empty() && k)
        DetectBoardPose(*image, scans, dataset, entry, *k, options, &state);
      else if (!image && !scans.empty())
        state.lidar.Refuse(ReasonCode::kNotDetected,
                           "not looked for: the board is found with the camera's help");
      return state;
    }
    lidar::LidarDetectionOptions lidar = options.lidar;
    if (const auto& box = dataset.LidarRoiOf(entry)) lidar.roi = *box;
    if (scans.empty())
      state.lidar.Refuse(ReasonCode::kUnreadable, no_scan);
    else
      state.lidar = lidar::DetectLidarTarget(scans, dataset.target, lidar);
    if (!image) {
      state.camera.Refuse(ReasonCode::kUnreadable, image.message());
      return state;
    }
    CameraDetectionOptions camera = options.camera;
    if (entry.image_roi) {
      const ImageRoi& r = *entry.image_roi;
      camera.segmentation.roi = cv::Rect(r.x, r.y, r.width, r.height);
    }
    state.camera = MeasureCameraRing(*image, k, dataset.target, camera);
    if (k) EstimateCameraPose(*k, dataset.target, &state.camera, camera);
  } catch (const std::exception& e) {
    state.load_error = std::string("internal error while detecting: ") + e.what();
  }
  return state;
}

bool Session::Detect(const std::atomic<bool>* cancel, const ProgressFn& progress) {
  // Poses are independent: one worker a core, each taking the next pose not detected yet.
  std::vector<size_t> todo;
  for (size_t i = 0; i < poses_.size(); ++i)
    if (!poses_[i].detected) todo.push_back(i);
  std::atomic<size_t> next{0}, done{0};
  std::mutex report;
  auto work = [&] {
    for (size_t k = next++; k < todo.size(); k = next++) {
      if (cancel && cancel->load()) return;
      const size_t i = todo[k];
      PoseState state = DetectPose(dataset_, dataset_.poses[i],
                                   IntrinsicsEstimated() ? nullptr : &intrinsics_, options_);
      std::lock_guard<std::mutex> lock(report);
      poses_[i] = std::move(state);
      ++done;
      if (progress)
        progress(
            "detecting pose " + std::to_string(done.load()) + "/" + std::to_string(todo.size()),
            static_cast<double>(done.load()) / todo.size());
    }
  };
  const size_t workers =
      std::min<size_t>(todo.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  const bool cancelled = cancel && cancel->load();
  if (!cancelled && IntrinsicsEstimated() && (!todo.empty() || !estimate_))
    EstimateIntrinsics(progress);
  if (!cancelled && !dataset_.target.IsRing() && !todo.empty()) ChooseBoards(&poses_);
  if (!cancelled && dataset_.target.IsRing() && !todo.empty()) FitForSpot();
  // Each newly detected pose's verdict, once it is final (with estimated intrinsics, only after
  // the estimate gave the camera side its pose).
  for (size_t i : todo) {
    const PoseState& p = poses_[i];
    if (!p.detected) continue;
    for (const std::string& why : p.unread_scans)
      LogWarning("pose '" + p.id + "': a scan is left out: " + why);
    if (p.Usable())
      LogInfo("pose '" + p.id + "': ok");
    else
      LogWarning("pose '" + p.id + "': " + p.Verdict());
  }
  return !cancelled;
}

void Session::FitForSpot() {
  std::vector<lidar::LidarDetection*> detections;
  for (PoseState& p : poses_)
    if (p.detected) detections.push_back(&p.lidar);
  const lidar::SpotEvidence spot = lidar::FitForLidarSpot(detections, dataset_.target.inner_radius);
  hole_shrink_.reset();
  if (!spot.Shows()) return;
  hole_shrink_ = spot.half_angle;
  char text[200];
  std::snprintf(text, sizeof text,
                "the lidar's spot: the hole looks %.1f +- %.1f mrad of its range smaller over %d "
                "poses; the circles are fitted with the radius they show",
                1000 * spot.half_angle, 1000 * spot.sigma, spot.poses);
  LogInfo(text);
}

}  // namespace ringcal::pipeline
