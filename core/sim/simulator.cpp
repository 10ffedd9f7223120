#include "sim/simulator.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "camera/projection.h"
#include "common/files.h"
#include "common/staged_outputs.h"
#include "common/version.h"
#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "sim/camera_sim.h"
#include "sim/contours.h"
#include "sim/lidar_sim.h"
#include "sim/pose_sampler.h"

namespace ringcal::sim {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// Simulated files carry no wall-clock time, so that a seed always gives the same bytes.
constexpr const char* kSimulatedTime = "1970-01-01T00:00:00Z";

// SeededRng purposes of a pose's random streams: its image's noise, its scans, its contours. The
// numbers are part of what a seed gives (`study` numbers its streams its own way): a new stream
// takes a new number, and an old one never changes.
enum PoseRngPurpose : int { kImageRng = 1, kScanRng = 2, kContourRng = 3 };

// Points per circle of the noisy ring contours written to contours.json (--pixel-noise). `study`
// draws its own contours with StudyOptions::contour_points, 360 by default: the two differ.
constexpr int kContourFilePoints = 180;

// The post of the `occluded` fault, in ring radii as the image shows the ring: its left and right
// edges right of the ring's centre and its half height; and its grey level. It hides part of the
// ring's right side; whether the detector notices depends on its min_edge_coverage.
constexpr double kOccluderLeftShare = 0.35, kOccluderRightShare = 0.75;
constexpr double kOccluderHalfHeightShare = 2.0;
constexpr double kOccluderGrey = 70;

// Where on the progress bar (0 to 1) rendering and scanning start, and how much of it each takes;
// placing the poses comes before them, writing the files after.
constexpr double kRenderProgressStart = 0.1, kRenderProgressSpan = 0.5;
constexpr double kScanProgressStart = 0.6, kScanProgressSpan = 0.35;

ordered_json Vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

ordered_json Mat4(const Eigen::Matrix4d& m) {
  ordered_json rows = ordered_json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

// A post standing in front of the right part of the ring, in the image only.
void Occlude(cv::Mat& ideal, const Board& target, const SimulationOptions& o) {
  const Rigid3 T_camera_board = o.T_camera_lidar * target.T_lidar_board;
  const Eigen::Vector2d c = ProjectPoint(o.camera, T_camera_board.translation());
  const Eigen::Vector2d e =
      ProjectPoint(o.camera, T_camera_board * Eigen::Vector3d(target.shape.outer_radius, 0, 0));
  const double r = (e - c).norm();
  const cv::Rect post(cv::Point(static_cast<int>(c.x() + kOccluderLeftShare * r),
                                static_cast<int>(c.y() - kOccluderHalfHeightShare * r)),
                      cv::Point(static_cast<int>(c.x() + kOccluderRightShare * r),
                                static_cast<int>(c.y() + kOccluderHalfHeightShare * r)));
  cv::rectangle(ideal, post, cv::Scalar(kOccluderGrey), cv::FILLED);
}

Status WriteJson(const fs::path& path, const ordered_json& j) {
  return WriteFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace

StatusOr<SimulationSummary> SimulateDataset(const SimulationOptions& o, const fs::path& out_dir,
                                            const fs::path& ground_truth,
                                            const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto report = [&](const std::string& stage, double fraction) {
    if (progress) progress(stage, fraction);
  };
  std::string why;
  if (!o.Check(&why)) return Status::Error(StatusCode::kBadValue, "simulation options: " + why);
  // Written whole or not at all: any return before the Commit below leaves nothing behind.
  StagedFolder folder(out_dir);
  if (!folder.status()) return folder.status();
  const fs::path& tmp = folder.path();
  std::error_code ec;
  const fs::path gt_path = ground_truth.empty() ? out_dir / "ground_truth.json" : ground_truth;
  if (!ground_truth.empty())  // written after the folder: checked before any work
    if (Status s = CheckWritable(ground_truth); !s.ok()) return s;

  std::mt19937_64 rng(o.seed);
  report("placing poses", 0.0);
  auto sampled = SamplePoses(o, rng);
  if (!sampled) return sampled.status();
  std::vector<SampledPose>& poses = *sampled;

  // Render every pose, then hand each pose the image its fault says it gets.
  const CameraRenderer renderer(o.camera, o.render);
  std::vector<cv::Mat> images;
  for (size_t i = 0; i < poses.size(); ++i) {
    report("rendering pose " + std::to_string(i + 1) + "/" + std::to_string(poses.size()),
           kRenderProgressStart + kRenderProgressSpan * i / poses.size());
    cv::Mat ideal = renderer.RenderIdeal(poses[i].scene, o.T_camera_lidar);
    if (poses[i].faults.occluded) Occlude(ideal, poses[i].scene.boards[0], o);
    std::mt19937_64 image_rng = SeededRng(o.seed, static_cast<int>(i), kImageRng);
    images.push_back(renderer.Finish(ideal, image_rng));
  }

  Dataset dataset;
  dataset.root = tmp;
  dataset.target = DatasetTarget(o.target);
  dataset.camera.image_width = o.camera.image_width;
  dataset.camera.image_height = o.camera.image_height;
  if (o.lidar.pattern == ScanPattern::kSpinning) dataset.lidar.layers = o.lidar.layers;
  if (o.write_intrinsics) {
    dataset.camera.intrinsics = "camera.yaml";
    const Status s = WriteIntrinsicsOpenCv(o.camera, tmp / "camera.yaml");
    if (!s.ok()) return folder.Unstaged(s);
  }

  ordered_json truth;
  truth["format"] = kTruthPosesFormat;
  truth["seed"] = o.seed;
  truth["T_camera_lidar"] = Mat4(o.T_camera_lidar.Matrix());
  truth["lidar"] = o.lidar.name;
  truth["poses"] = ordered_json::array();
  ordered_json contours;
  contours["format"] = kContoursFormat;
  contours["sigma_px"] = o.contour_noise_px;
  contours["poses"] = ordered_json::array();

  CalibrationResult gt;
  gt.T_camera_lidar = o.T_camera_lidar;
  gt.intrinsics = o.camera;
  gt.camera_model = IntrinsicsSource::kGiven;
  gt.created = kSimulatedTime;
  gt.software = std::string(kSoftware) + " simulate (seed " + std::to_string(o.seed) + ")";

  int scans_written = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const SampledPose& pose = poses[i];
    report("scanning pose " + std::to_string(i + 1) + "/" + std::to_string(poses.size()),
           kScanProgressStart + kScanProgressSpan * i / poses.size());
    fs::create_directories(tmp / pose.id, ec);
    PoseEntry entry;
    entry.id = pose.id;
    entry.image = pose.id + "/image." + o.image_format;
    const int image_index =
        pose.faults.swapped_with >= 0 ? pose.faults.swapped_with : static_cast<int>(i);
    Status s = WriteImage(tmp / entry.image, images[static_cast<size_t>(image_index)]);
    if (!s.ok()) return folder.Unstaged(s);
    std::mt19937_64 scan_rng = SeededRng(o.seed, static_cast<int>(i), kScanRng);
    for (int k = 0; k < o.scans_per_pose; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "/scan_%03d.pcd", k);
      entry.scans.push_back(pose.id + name);
      s = WriteScanPcd(SimulateScan(pose.scene, o.lidar, scan_rng), tmp / entry.scans.back());
      if (!s.ok()) return folder.Unstaged(s);
      ++scans_written;
    }
    dataset.poses.push_back(entry);

    const Board& target = pose.scene.boards[0];
    const Rigid3 T_camera_board = o.T_camera_lidar * target.T_lidar_board;
    ordered_json p;
    p["id"] = pose.id;
    p["T_lidar_board"] = Mat4(target.T_lidar_board.Matrix());
    p["centre_lidar"] = Vec(BoardCentre(target.T_lidar_board));
    p["normal_lidar"] = Vec(BoardNormal(target.T_lidar_board));
    p["centre_camera"] = Vec(BoardCentre(T_camera_board));
    p["normal_camera"] = Vec(BoardNormal(T_camera_board));
    p[o.target.IsChessboard() ? "beams_on_board" : "beams_through_hole"] = pose.beams_through_hole;
    p["image_of"] = poses[static_cast<size_t>(image_index)].id;
    p["fault"] = pose.faults.Describe();
    if (pose.scene.boards.size() > 1) {
      ordered_json others = ordered_json::array();
      for (size_t b = 1; b < pose.scene.boards.size(); ++b)
        others.push_back(Mat4(pose.scene.boards[b].T_lidar_board.Matrix()));
      p["T_lidar_distractors"] = others;
    }
    truth["poses"].push_back(p);

    PoseOutcome outcome;
    outcome.id = pose.id;
    const PoseFaults& f = pose.faults;
    outcome.used = f.swapped_with < 0 && !f.occluded && !f.few_layers && !f.second_target;
    // A fault the simulator put in, not a detector's finding: no code says which one.
    if (!outcome.used) outcome.Refuse(ReasonCode::kUnspecified, "simulated fault: " + f.Describe());
    gt.poses.push_back(outcome);

    if (o.contour_noise_px > 0) {
      std::mt19937_64 contour_rng = SeededRng(o.seed, static_cast<int>(i), kContourRng);
      ordered_json c;
      c["id"] = pose.id;
      for (const auto& [key, radius] :
           {std::pair{"outer", o.target.outer_radius}, std::pair{"inner", o.target.inner_radius}}) {
        ordered_json pts = ordered_json::array();
        for (const Eigen::Vector2d& q :
             RingContour(target, o.T_camera_lidar, o.camera, radius, kContourFilePoints,
                         o.contour_noise_px, contour_rng))
          pts.push_back({q.x(), q.y()});
        c[key] = pts;
      }
      contours["poses"].push_back(c);
    }
  }

  Status s = WriteDatasetManifest(dataset, tmp / kManifestName);
  if (!s.ok()) return folder.Unstaged(s);
  s = WriteJson(tmp / "truth_poses.json", truth);
  if (!s.ok()) return folder.Unstaged(s);
  if (o.contour_noise_px > 0) {
    s = WriteJson(tmp / "contours.json", contours);
    if (!s.ok()) return folder.Unstaged(s);
  }
  const bool gt_inside = ground_truth.empty();
  if (gt_inside) {
    s = WriteResult(gt, tmp / "ground_truth.json");
    if (!s.ok()) return folder.Unstaged(s);
  }
  s = folder.Commit();
  if (!s.ok()) return s;
  if (!gt_inside) {
    s = WriteResult(gt, gt_path);
    if (!s.ok()) return s;
  }
  report("done", 1.0);

  SimulationSummary summary;
  summary.poses = static_cast<int>(poses.size());
  summary.scans = scans_written;
  summary.dataset = out_dir;
  summary.ground_truth = gt_path;
  summary.truth_poses = out_dir / "truth_poses.json";
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ringcal::sim
