#include "pipeline/board_pose.h"

#include <algorithm>
#include <cmath>

#include "geometry/rotation.h"
#include "lidar/board_finder.h"

namespace ringcal::pipeline {

namespace {

// The chosen candidate as the pose's lidar detection (what the views, reports and verdicts read).
void TakeCandidate(PoseState* s, int choice) {
  s->board_choice = choice;
  const lidar::PlainBoardDetection& c = s->board_candidates[static_cast<size_t>(choice)];
  lidar::LidarDetection& d = s->lidar;
  d.usable = c.usable;
  d.verdict = c.verdict;
  d.code = c.code;
  d.centre = c.rectangle.usable ? c.rectangle.centre : Eigen::Vector3d::Zero();
  d.normal = c.plane.normal;
  d.board_points = c.board_points;
  d.board_plane = c.plane;
  d.border.clear();
  for (size_t i = 0; i < c.edge_points.size(); ++i) {
    lidar::BorderPoint b;
    b.point = c.edge_points[i];
    b.layer = c.edge_layers[i];
    b.residual = i < c.rectangle.residuals.size() ? c.rectangle.residuals[i] : 0.0;
    d.border.push_back(b);
  }
  d.border_rms = c.rectangle.edge_rms;
  d.layers_on_hole = c.layers_on_board;
  d.notes.clear();  // the other candidates, what they were judged
  for (size_t i = 0; i < s->board_candidates.size(); ++i)
    if (static_cast<int>(i) != choice)
      d.notes.push_back("a board-sized flat object at " +
                        lidar::FormatPoint(s->board_candidates[i].rectangle.centre) + ": " +
                        s->board_candidates[i].verdict);
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

// How far (deg) a lidar candidate's normal may lie from the camera board's.
double Tolerance(const lidar::PlainBoardDetection& c) {
  return std::max(kBoardNormalAgreementDeg, kBoardNormalSigmas * c.normal_sigma * 180 / M_PI);
}

// Two camera boards closer than this in direction fix no rotation between them (deg).
constexpr double kMinBoardPairSpreadDeg = 10.0;
// The fewest poses with board candidates among which boards are chosen together: fewer leave no
// majority to tell the board from a wall.
constexpr size_t kMinPosesToChoose = 3;

}  // namespace

void DetectBoardPose(const cv::Mat& gray, const std::vector<Scan>& scans, const Dataset& dataset,
                     const PoseEntry& entry, const Intrinsics& k, const SessionOptions& options,
                     PoseState* s) {
  const TargetSpec& target = dataset.target;
  TakeCameraBoard(DetectChessboardPose(gray, k, target, options.chessboard), s);

  // No box: every point.
  std::optional<LidarBox> roi = options.lidar.roi;
  if (const auto& box = dataset.LidarRoiOf(entry)) roi = *box;
  const bool boxed = roi.has_value();
  std::vector<lidar::Beam> beams;
  for (size_t i = 0; i < scans.size(); ++i)
    for (lidar::Beam& b : lidar::ToBeams(scans[i], static_cast<int>(i), options.lidar.layers))
      if (!roi || roi->Contains(b.point.x(), b.point.y(), b.point.z())) beams.push_back(b);
  lidar::LidarDetection& d = s->lidar;
  for (const lidar::Beam& b : beams) d.layers = std::max(d.layers, b.layer + 1);
  if (beams.empty()) {
    if (boxed)
      d.Refuse(ReasonCode::kRegionEmpty, "no lidar point inside the region of interest");
    else
      d.Refuse(ReasonCode::kTooFewPoints, "the scans hold no point");
    return;
  }
  if (std::any_of(beams.begin(), beams.end(), [](const lidar::Beam& b) { return b.layer < 0; })) {
    d.Refuse(ReasonCode::kUnsupported,
             "the scans have no layers (a non-repetitive lidar): ringcal finds a chessboard's "
             "board in the layers of a spinning lidar only, so far");
    return;
  }
  s->board_candidates =
      lidar::FindPlainBoards(beams, static_cast<int>(scans.size()), target, options.plain_board);
  if (s->board_candidates.empty()) {
    d.Refuse(ReasonCode::kNoTarget,
             "no flat object of the board's size in the scan (is the board in the lidar's view, "
             "clear of the wall behind it?)");
    return;
  }
  TakeCandidate(s, 0);
}

void ChooseBoards(std::vector<PoseState>* poses) {
  std::vector<PoseState*> seen;
  for (PoseState& p : *poses)
    if (p.detected && p.load_error.empty() && p.camera.usable && !p.board_candidates.empty())
      seen.push_back(&p);
  if (seen.size() < kMinPosesToChoose) return;
  auto usable = [](const PoseState* p, size_t c) { return p->board_candidates[c].usable; };
  std::vector<int> best;
  size_t best_count = 0;
  double best_spread = INFINITY;
  for (size_t i = 0; i < seen.size(); ++i)
    for (size_t j = i + 1; j < seen.size(); ++j) {
      const Eigen::Vector3d &ci = seen[i]->camera.normal, &cj = seen[j]->camera.normal;
      if (AngleDeg(ci, cj) < kMinBoardPairSpreadDeg) continue;
      for (size_t a = 0; a < seen[i]->board_candidates.size(); ++a)
        for (size_t b = 0; b < seen[j]->board_candidates.size(); ++b) {
          if (!usable(seen[i], a) || !usable(seen[j], b)) continue;
          const Eigen::Vector3d& li = seen[i]->board_candidates[a].plane.normal;
          const Eigen::Vector3d& lj = seen[j]->board_candidates[b].plane.normal;
          const double pair_tolerance = std::max(Tolerance(seen[i]->board_candidates[a]),
                                                 Tolerance(seen[j]->board_candidates[b]));
          if (std::abs(AngleDeg(li, lj) - AngleDeg(ci, cj)) > pair_tolerance) continue;
          // The rotation taking the two lidar normals (and their cross product) onto the
          // camera's: the rotation nearest to the sum of the camera-lidar outer products.
          const Eigen::Matrix3d R =
              NearestRotation(ci * li.transpose() + cj * lj.transpose() +
                              ci.cross(cj).normalized() * li.cross(lj).normalized().transpose());
          std::vector<int> pick(seen.size(), -1);
          size_t count = 0;
          double spread = 0;
          for (size_t p = 0; p < seen.size(); ++p) {
            double closest = INFINITY;  // in tolerances
            for (size_t c = 0; c < seen[p]->board_candidates.size(); ++c) {
              if (!usable(seen[p], c)) continue;
              const lidar::PlainBoardDetection& candidate = seen[p]->board_candidates[c];
              const double angle = AngleDeg(R * candidate.plane.normal, seen[p]->camera.normal) /
                                   Tolerance(candidate);
              if (angle < std::min(1.0, closest)) closest = angle, pick[p] = static_cast<int>(c);
            }
            if (pick[p] >= 0) ++count, spread += closest;
          }
          if (count > best_count || (count == best_count && spread < best_spread))
            best_count = count, best_spread = spread, best = pick;
        }
    }
  if (best.empty()) return;
  for (size_t p = 0; p < seen.size(); ++p) {
    if (best[p] >= 0) {
      TakeCandidate(seen[p], best[p]);
      continue;
    }
    if (!seen[p]->lidar.usable) continue;  // no usable candidate: its own verdict stands
    seen[p]->lidar.usable = false;
    seen[p]->lidar.code = ReasonCode::kDisagrees;
    seen[p]->lidar.verdict =
        "none of the " + std::to_string(seen[p]->board_candidates.size()) +
        " board-sized flat objects in the scan turns with the camera's board (their normals "
        "disagree by more than " +
        std::to_string(static_cast<int>(kBoardNormalAgreementDeg)) + " deg, or " +
        std::to_string(static_cast<int>(kBoardNormalSigmas)) +
        " times their 1-sigma, with the rotation the other poses agree on)";
  }
}

void TakeCameraBoard(const ChessboardCameraDetection& board, PoseState* s) {
  s->board_camera = board;
  CameraDetection& c = s->camera;
  c.usable = board.usable;
  c.verdict = board.verdict;
  c.code = board.code;
  c.centre = board.centre;
  // The pose's translation is the board centre's, perturbed in the camera frame.
  c.centre_covariance = board.covariance.block<3, 3>(3, 3);
  c.normal = board.normal;
  c.rms_px = board.rms_px;
  c.image_width = board.image_width;
  c.image_height = board.image_height;
}

extrinsic::PosePair BoardPair(const PoseState& pose) {
  return BoardPair(pose, pose.board_camera);
}

extrinsic::PosePair BoardPair(const PoseState& pose, const ChessboardCameraDetection& board) {
  extrinsic::Feature lidar, camera;
  lidar.id = camera.id = "board";
  lidar.centre = pose.lidar.centre;
  lidar.normal = pose.lidar.normal;
  lidar.surface = pose.lidar.board_points;
  for (const lidar::BorderPoint& b : pose.lidar.border) lidar.edges.push_back(b.point);
  camera.centre = board.centre;
  camera.normal = board.normal;
  const auto& o = board.outline;
  for (size_t i = 0; i < o.size(); ++i) camera.outline.push_back({o[i], o[(i + 1) % o.size()]});
  extrinsic::PosePair pair;
  pair.id = pose.id;
  pair.features.push_back({lidar, camera});
  return pair;
}

}  // namespace ringcal::pipeline
