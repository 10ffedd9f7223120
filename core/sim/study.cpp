#include "sim/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "camera/camera_detector.h"
#include "camera/ellipse_fit.h"
#include "camera/target_intrinsics.h"
#include "extrinsic/calibrate.h"
#include "extrinsic/joint_refine.h"
#include "geometry/rotation.h"
#include "lidar/lidar_detector.h"
#include "pipeline/ring_pair.h"
#include "sim/contours.h"
#include "sim/lidar_sim.h"
#include "sim/number_text.h"
#include "sim/pose_sampler.h"

namespace ringcal::sim {

namespace {

constexpr extrinsic::Method kMethods[] = {extrinsic::Method::kRefine, extrinsic::Method::kIcp};
constexpr size_t kMethodCount = std::size(kMethods);

// Each trial draws from generators of its own per purpose (and noise level), SeededRng(seed,
// trial, purpose), so that every test sees the same poses, scans and contours of a trial: the
// tests differ by the camera model only. The contours and the perturbed intrinsics take one
// stream per noise level, purpose kContourRng + n and kIntrinsicsRng + n for level n. The numbers
// are part of what a seed gives: a new stream takes a new number, an old one never changes.
enum TrialRngPurpose : int { kPoseRng = 0, kScanRng = 1, kContourRng = 2, kIntrinsicsRng = 100 };
// Noise levels a study may take: the contours' streams of the last level stay below the
// intrinsics' first (98 levels, purposes 2 to 99).
constexpr size_t kMaxNoiseLevels = kIntrinsicsRng - kContourRng;

// StudyOptions::Check's limits. Trials: they bound a study's run time and its rows in memory.
constexpr int kMaxStudyTrials = 100000;
// Contour points per circle: an ellipse has 5 unknowns, 8 points leave some to spare. At most about
// one a pixel of a ring filling a 4000-pixel-wide study camera (~12000 px round; the paper's is
// 640 wide): more say nothing new, and every trial's fits take time and memory with them.
constexpr int kMinContourPoints = 8, kMaxContourPoints = 12000;
// The perturbed intrinsics' noise stays below these: relative focal noise (50 % is no camera
// model) and principal point noise, px (the perturbed point stays near the image's middle).
constexpr double kMaxFocalNoise = 0.5, kMaxCentreNoisePx = 100;

// What a trial shares across tests and noise levels: the poses and their lidar circles.
struct TrialScene {
  std::vector<SampledPose> poses;
  std::vector<lidar::LidarDetection> lidar;
};

StatusOr<TrialScene> MakeScene(const StudyOptions& o, int trial) {
  SimulationOptions rig = o.rig;
  rig.seed = o.seed + static_cast<uint64_t>(trial);
  std::mt19937_64 pose_rng = SeededRng(o.seed, trial, kPoseRng);
  auto poses = SamplePoses(rig, pose_rng);
  if (!poses) return poses.status();
  TrialScene scene;
  scene.poses = std::move(*poses);
  std::mt19937_64 scan_rng = SeededRng(o.seed, trial, kScanRng);
  for (const SampledPose& pose : scene.poses) {
    std::vector<Scan> scans;
    for (int k = 0; k < rig.scans_per_pose; ++k)
      scans.push_back(SimulateScan(pose.scene, rig.lidar, scan_rng));
    scene.lidar.push_back(lidar::DetectLidarTarget(scans, DatasetTarget(rig.target)));
  }
  return scene;
}

// The two noisy contours of every pose, with their fitted ellipses.
std::vector<RingView> ContourViews(const StudyOptions& o, const TrialScene& scene, double noise,
                                   int trial, int noise_index) {
  std::mt19937_64 rng = SeededRng(o.seed, trial, kContourRng + noise_index);
  std::vector<RingView> views;
  for (const SampledPose& pose : scene.poses) {
    RingView v;
    v.id = pose.id;
    const Board& board = pose.scene.boards[0];
    v.outer_edges = RingContour(board, o.rig.T_camera_lidar, o.rig.camera,
                                o.rig.target.outer_radius, o.contour_points, noise, rng);
    v.inner_edges = RingContour(board, o.rig.T_camera_lidar, o.rig.camera,
                                o.rig.target.inner_radius, o.contour_points, noise, rng);
    // The ring detector's own fit (its pose is then refined on the points, as the product's).
    const auto outer = FitEllipseGeometric(v.outer_edges, std::nullopt, RingEllipseFitOptions());
    const auto inner = FitEllipseGeometric(v.inner_edges, std::nullopt, RingEllipseFitOptions());
    if (!outer || !inner) continue;
    v.outer = *outer;
    v.inner = *inner;
    views.push_back(std::move(v));
  }
  return views;
}

// The intrinsics a test's trial works with (see the header); estimated ones with their
// covariance, which the camera circles then share (as the session's pairs do).
struct StudyCamera {
  Intrinsics k;
  std::optional<Eigen::Matrix4d> covariance;
};

StatusOr<StudyCamera> StudyIntrinsicsFor(const StudyOptions& o, const std::vector<RingView>& views,
                                         int test, int trial, int noise_index) {
  const Intrinsics& truth = o.rig.camera;
  if (o.intrinsics == StudyIntrinsics::kPerturbed) {
    // The same draw for both tests: they differ by the model only.
    std::mt19937_64 rng = SeededRng(o.seed, trial, kIntrinsicsRng + noise_index);
    Intrinsics k = PerturbIntrinsics(truth, o.focal_noise, o.centre_noise_px, rng);
    if (test == 1) k.fx = k.fy = 0.5 * (k.fx + k.fy);
    return StudyCamera{k, std::nullopt};
  }
  TargetIntrinsicsOptions t;
  t.model = test == 1 ? IntrinsicsSource::kOneFocal : IntrinsicsSource::kTwoFocal;
  t.principal_point = Eigen::Vector2d(truth.cx, truth.cy);
  t.image_width = truth.image_width;
  t.image_height = truth.image_height;
  t.outer_radius = o.rig.target.outer_radius;
  t.inner_radius = o.rig.target.inner_radius;
  const TargetIntrinsicsResult k = EstimateIntrinsicsFromRings(views, t);
  if (!k.usable) return Status::Error(StatusCode::kNotDetermined, "intrinsics: " + k.verdict);
  return StudyCamera{k.intrinsics, k.covariance};
}

// The solver's pair of a pose as the session builds it: both circles with their covariances,
// and with estimated intrinsics the part of the camera circle's that every pose shares.
extrinsic::PosePair StudyPair(const std::string& id, const lidar::LidarDetection& lidar,
                              const CameraDetection& camera, const StudyCamera& k, int test,
                              const TargetSpec& target) {
  extrinsic::PosePair pair = pipeline::RingPair(id, lidar, camera, target.inner_radius);
  if (k.covariance)
    pipeline::AddIntrinsicsShare(camera, k.k, *k.covariance, test == 1, target, {},
                                 &pair.features.front().camera);
  return pair;
}

// A row for every method of one test at one noise level, not solved (yet), with the reason.
std::vector<StudyRow> Unsolved(int test, double noise, int trial, const std::string& why) {
  std::vector<StudyRow> rows(kMethodCount);
  for (size_t m = 0; m < kMethodCount; ++m) {
    rows[m].test = test;
    rows[m].noise_px = noise;
    rows[m].trial = trial;
    rows[m].method = extrinsic::ToString(kMethods[m]);
    rows[m].verdict = why;
  }
  return rows;
}

// A contour view's circle in the camera frame under `k`, as the session's camera side takes it.
CameraDetection ViewPose(const RingView& v, const Intrinsics& k, const TargetSpec& target) {
  CameraDetection d;
  d.ring_measured = true;
  d.outer = v.outer;
  d.inner = v.inner;
  d.outer_ideal = v.outer_edges;
  d.inner_ideal = v.inner_edges;
  EstimateCameraPose(k, target, &d);
  return d;
}

// The "joint" row: from the refinement `solved` with the rings' intrinsics `k`, the intrinsics
// refined with the lidar circles of the poses it used, and the refinement again with them.
StudyRow SolveJoint(const StudyOptions& o, const TrialScene& scene,
                    const std::vector<RingView>& views,
                    const std::vector<extrinsic::PosePair>& pairs,
                    const extrinsic::CalibrateSummary& solved, const StudyCamera& k, int test,
                    double noise, int trial) {
  StudyRow r = Unsolved(test, noise, trial, "").front();
  r.method = "joint";
  const TargetSpec target = DatasetTarget(o.rig.target);
  std::vector<extrinsic::JointPose> joint;
  for (size_t p = 0; p < pairs.size(); ++p) {
    if (!solved.poses[p].used) continue;
    for (size_t i = 0; i < scene.poses.size(); ++i) {
      if (scene.poses[i].id != pairs[p].id) continue;
      extrinsic::JointPose j;
      for (const RingView& v : views)
        if (v.id == pairs[p].id) j.view = v;
      const lidar::LidarDetection& l = scene.lidar[i];
      j.lidar_centre = l.centre;
      j.lidar_normal = l.normal;
      j.lidar_centre_covariance = l.centre_covariance;
      j.lidar_normal_covariance = l.normal_covariance;
      joint.push_back(j);
    }
  }
  extrinsic::JointOptions jo;
  jo.one_focal = test == 1;
  jo.principal_point_held = true;  // as the rings' estimate holds it (see the header)
  jo.outer_radius = target.outer_radius;
  jo.inner_radius = target.inner_radius;
  const extrinsic::JointResult j =
      extrinsic::RefineIntrinsicsWithLidar(joint, k.k, solved.T_camera_lidar, jo);
  if (!j.usable) {
    r.verdict = j.verdict;
    return r;
  }
  std::vector<extrinsic::PosePair> again;
  for (const extrinsic::JointPose& p : joint) {
    const CameraDetection d = ViewPose(p.view, j.intrinsics, target);
    if (!d.usable) continue;
    // The joint estimate's covariance, as the session's pairs take it after the refinement.
    for (size_t i = 0; i < scene.poses.size(); ++i)
      if (scene.poses[i].id == p.view.id)
        again.push_back(StudyPair(p.view.id, scene.lidar[i], d,
                                  StudyCamera{j.intrinsics, j.intrinsics_covariance}, test,
                                  target));
  }
  extrinsic::CalibrateOptions c;
  c.leave_one_out = false;
  c.refuse_inconsistent = false;  // the study measures the error; whether to trust it is not asked
  const extrinsic::CalibrateSummary s = extrinsic::Calibrate(again, c);
  if (s.outcome != extrinsic::CalibrateSummary::Outcome::kOk) {
    r.verdict = s.message;
    return r;
  }
  const Intrinsics& truth = o.rig.camera;
  r.usable = true;
  r.fx_error_percent = 100 * (j.intrinsics.fx - truth.fx) / truth.fx;
  r.fy_error_percent = 100 * (j.intrinsics.fy - truth.fy) / truth.fy;
  r.translation_mm = 1000 * TranslationDistance(s.T_camera_lidar, o.rig.T_camera_lidar);
  r.rotation_deg = RotationDistance(s.T_camera_lidar, o.rig.T_camera_lidar) * 180 / M_PI;
  r.poses_used = static_cast<int>(
      std::count_if(s.poses.begin(), s.poses.end(), [](const auto& p) { return p.used; }));
  return r;
}

// Rows for every method of one test at one noise level.
std::vector<StudyRow> SolveTest(const StudyOptions& o, const TrialScene& scene,
                                const std::vector<RingView>& views, int test, double noise,
                                int trial, int noise_index) {
  const Intrinsics& truth = o.rig.camera;
  auto k = StudyIntrinsicsFor(o, views, test, trial, noise_index);
  if (!k) return Unsolved(test, noise, trial, k.message());
  std::vector<StudyRow> rows = Unsolved(test, noise, trial, "");
  const TargetSpec target = DatasetTarget(o.rig.target);
  std::vector<extrinsic::PosePair> pairs;
  for (const RingView& v : views) {
    size_t i = 0;
    while (i < scene.poses.size() && scene.poses[i].id != v.id) ++i;
    if (i == scene.poses.size() || !scene.lidar[i].usable) continue;
    const CameraDetection d = ViewPose(v, k->k, target);
    if (!d.usable) continue;
    pairs.push_back(StudyPair(v.id, scene.lidar[i], d, *k, test, target));
  }
  for (size_t m = 0; m < kMethodCount; ++m) {
    StudyRow& r = rows[m];
    r.fx_error_percent = 100 * (k->k.fx - truth.fx) / truth.fx;
    r.fy_error_percent = 100 * (k->k.fy - truth.fy) / truth.fy;
    extrinsic::CalibrateOptions c;
    c.method = kMethods[m];
    c.leave_one_out = false;
    c.refuse_inconsistent = false;
    const extrinsic::CalibrateSummary s = extrinsic::Calibrate(pairs, c);
    if (s.outcome != extrinsic::CalibrateSummary::Outcome::kOk) {
      r.verdict = s.message;
      continue;
    }
    r.usable = true;
    r.translation_mm = 1000 * TranslationDistance(s.T_camera_lidar, o.rig.T_camera_lidar);
    r.rotation_deg = RotationDistance(s.T_camera_lidar, o.rig.T_camera_lidar) * 180 / M_PI;
    r.poses_used = static_cast<int>(
        std::count_if(s.poses.begin(), s.poses.end(), [](const auto& p) { return p.used; }));
    if (kMethods[m] == extrinsic::Method::kRefine && o.intrinsics == StudyIntrinsics::kJoint)
      rows.push_back(SolveJoint(o, scene, views, pairs, s, *k, test, noise, trial));
  }
  return rows;
}

// Every row of one trial, by test, noise and method.
std::vector<StudyRow> RunTrial(const StudyOptions& o, int trial) {
  std::vector<StudyRow> rows;
  auto scene = MakeScene(o, trial);
  for (size_t n = 0; n < o.noise_px.size(); ++n) {
    const double noise = o.noise_px[n];
    std::vector<RingView> views;
    if (scene) views = ContourViews(o, *scene, noise, trial, static_cast<int>(n));
    for (int test : o.tests) {
      const std::vector<StudyRow> solved =
          scene ? SolveTest(o, *scene, views, test, noise, trial, static_cast<int>(n))
                : Unsolved(test, noise, trial, "poses: " + scene.message());
      rows.insert(rows.end(), solved.begin(), solved.end());
    }
  }
  return rows;
}

}  // namespace

std::string ToString(StudyIntrinsics intrinsics) {
  switch (intrinsics) {
    case StudyIntrinsics::kPerturbed:
      return "perturbed";
    case StudyIntrinsics::kEstimated:
      return "estimated";
    case StudyIntrinsics::kJoint:
      return "joint";
  }
  return "perturbed";
}

std::string StudyCameraModel(int test) {
  return test == 1 ? "one-focal" : "two-focal";
}

bool StudyOptions::Check(std::string* why) const {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (tests.empty()) return fail("no test chosen");
  for (int t : tests)
    if (t != 1 && t != 2) return fail("--test must be 1, 2 or all");
  if (trials < 1 || trials > kMaxStudyTrials)
    return fail("--trials must be 1 to " + std::to_string(kMaxStudyTrials));
  if (noise_px.empty()) return fail("no noise level");
  if (noise_px.size() > kMaxNoiseLevels)
    return fail("--noise lists " + std::to_string(noise_px.size()) + " levels; at most " +
                std::to_string(kMaxNoiseLevels));
  for (size_t i = 0; i < noise_px.size(); ++i) {
    if (!(noise_px[i] >= 0 && noise_px[i] <= kMaxContourNoisePx))
      return fail("noise levels must be 0 to " + NumberText(kMaxContourNoisePx) + " px");
    for (size_t j = 0; j < i; ++j)
      if (noise_px[j] == noise_px[i]) return fail("--noise lists a level twice");
  }
  if (contour_points < kMinContourPoints || contour_points > kMaxContourPoints)
    return fail("contour points per circle must be " + std::to_string(kMinContourPoints) + " to " +
                std::to_string(kMaxContourPoints));
  if (threads < 0) return fail("threads must not be negative");
  if (!(focal_noise >= 0 && focal_noise < kMaxFocalNoise))
    return fail("--focal-noise must be 0 to " + NumberText(100 * kMaxFocalNoise) + " %");
  if (!(centre_noise_px >= 0 && centre_noise_px < kMaxCentreNoisePx))
    return fail("--centre-noise must be 0 to " + NumberText(kMaxCentreNoisePx) + " px");
  return rig.Check(why);
}

StatusOr<StudyResult> RunStudy(const StudyOptions& o, const ProgressFn& progress,
                               const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  std::string why;
  if (!o.Check(&why)) return Status::Error(StatusCode::kBadValue, "study options: " + why);
  {
    // The rig must be able to hold the poses at all before the trials start (trial 0's poses).
    std::mt19937_64 rng = SeededRng(o.seed, 0, kPoseRng);
    auto poses = SamplePoses(o.rig, rng);
    if (!poses) return poses.status().Prefixed("study rig: ");
  }
  std::vector<std::vector<StudyRow>> per_trial(static_cast<size_t>(o.trials));
  std::atomic<int> next{0}, done{0};
  std::mutex report;
  std::vector<std::string> errors;
  auto work = [&] {
    for (int t = next++; t < o.trials; t = next++) {
      if (cancel && *cancel) return;
      try {
        per_trial[static_cast<size_t>(t)] = RunTrial(o, t);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(report);
        errors.push_back("trial " + std::to_string(t + 1) + ": " + e.what());
      }
      const int finished = ++done;
      if (progress) {
        const std::lock_guard<std::mutex> lock(report);
        progress("trial " + std::to_string(finished) + "/" + std::to_string(o.trials),
                 static_cast<double>(finished) / o.trials);
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = std::min(o.trials, o.threads > 0 ? o.threads : static_cast<int>(cores));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  if (cancel && *cancel) return Status::Error(StatusCode::kCancelled, "the study was cancelled");
  if (!errors.empty())
    return Status::Error(StatusCode::kInternal, "internal error in " + errors.front());

  StudyResult result;
  result.options = o;
  for (int test : o.tests)
    for (double noise : o.noise_px)
      for (const auto& trial : per_trial)
        for (const StudyRow& r : trial)
          if (r.test == test && r.noise_px == noise) result.rows.push_back(r);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ringcal::sim
