// A first transform for a real chessboard recording, board plane against board plane (the
// classical plane-to-plane solution): until the chessboard target is ringcal's own (issue 19),
// this is how the lens models are checked on real data, by the overlay of its result.
//   ringcal_bench_real_planes DATASET INTRINSICS COLSxROWS SQUARE_M RESULT_OUT
// Per pose: the chessboard's corners (findChessboardCornersSB), its pose by PnP on the corners'
// rays through the lens model (fisheye too); in the scan, the board among the clutter as the
// flat part of a plane (RANSAC, then connected parts) of the board's size. Then the rotation
// from the normals (Kabsch) and the translation from the planes' distances, the poses that
// disagree (over 3 deg or 5 cm) left out once. Writes a result file for `ringcal overlay`.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/calib3d.hpp>

#include "camera/projection.h"
#include "io/dataset.h"
#include "io/image_io.h"
#include "io/intrinsics_io.h"
#include "io/result.h"
#include "io/scan_io.h"
#include "lidar/point_grid.h"
#include "lidar/ransac_plane.h"

using namespace ringcal;

namespace {

struct Plane {
  Eigen::Vector3d normal, centre;  // normal toward the sensor
};

std::optional<Plane> CameraBoard(const cv::Mat& gray, const Intrinsics& k, cv::Size pattern,
                                 double square) {
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCornersSB(gray, pattern, corners, cv::CALIB_CB_EXHAUSTIVE)) return {};
  std::vector<Eigen::Vector2d> px;
  for (const auto& c : corners) px.emplace_back(c.x, c.y);
  std::vector<cv::Point2d> normalised;
  for (const Eigen::Vector2d& n : UndistortPixels(k, px)) normalised.emplace_back(n.x(), n.y());
  std::vector<cv::Point3d> object;
  for (int r = 0; r < pattern.height; ++r)
    for (int c = 0; c < pattern.width; ++c) object.emplace_back(c * square, r * square, 0);
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(object, normalised, cv::Matx33d::eye(), cv::noArray(), rvec, tvec)) return {};
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Plane p;
  p.normal = Eigen::Vector3d(R(0, 2), R(1, 2), R(2, 2));
  const Eigen::Vector3d mid((pattern.width - 1) * square / 2, (pattern.height - 1) * square / 2, 0);
  Eigen::Matrix3d Re;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Re(i, j) = R(i, j);
  p.centre = Re * mid + Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
  if (p.normal.dot(p.centre) > 0) p.normal = -p.normal;
  return p;
}

// The flat parts of the scan the size of a board of width x height: up to 12 planes taken out in
// turn, each one's connected parts judged by their extent along their two principal axes.
std::vector<Plane> LidarBoards(const Scan& scan, double width, double height) {
  std::vector<Eigen::Vector3d> left;
  for (const ScanPoint& p : scan.points)
    if (Eigen::Vector3d(p.x, p.y, p.z).norm() > 0.5) left.emplace_back(p.x, p.y, p.z);
  std::vector<Plane> found;
  for (int plane = 0; plane < 12 && left.size() > 50; ++plane) {
    const auto fit = lidar::FindLargestPlane(left, 0.03, 500);
    if (!fit || fit->inliers.size() < 30) break;
    std::vector<lidar::Beam> beams;
    for (size_t i : fit->inliers) beams.push_back({left[i], left[i].norm(), 0, 0, -1, 0});
    std::vector<const lidar::Beam*> refs;
    for (const auto& b : beams) refs.push_back(&b);
    for (const auto& part : lidar::ConnectedParts(refs, 0.2)) {
      if (part.size() < 30) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (size_t i : part) mean += beams[i].point / static_cast<double>(part.size());
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
      for (size_t i : part) cov += (beams[i].point - mean) * (beams[i].point - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
      double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
      for (size_t i : part)
        for (int a = 0; a < 3; ++a) {
          const double s = eig.eigenvectors().col(a).dot(beams[i].point - mean);
          lo[a] = std::min(lo[a], s);
          hi[a] = std::max(hi[a], s);
        }
      const double thickness = hi[0] - lo[0], minor = hi[1] - lo[1], major = hi[2] - lo[2];
      // The board's extents lie between its sides and its diagonal, whichever way it is turned.
      const double diagonal = std::hypot(width, height);
      if (thickness > 0.08 || major > 1.15 * diagonal || major < 0.8 * std::min(width, height) ||
          minor < 0.5 * std::min(width, height) || minor > 1.1 * diagonal)
        continue;
      Plane p;
      p.normal = eig.eigenvectors().col(0);
      p.centre = mean;
      if (p.normal.dot(p.centre) > 0) p.normal = -p.normal;
      found.push_back(p);
    }
    std::vector<Eigen::Vector3d> rest;
    std::vector<bool> inlier(left.size(), false);
    for (size_t i : fit->inliers) inlier[i] = true;
    for (size_t i = 0; i < left.size(); ++i)
      if (!inlier[i]) rest.push_back(left[i]);
    left.swap(rest);
  }
  return found;
}

Eigen::Matrix3d Kabsch(const std::vector<Eigen::Vector3d>& from,
                       const std::vector<Eigen::Vector3d>& to) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) H += from[i] * to[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

// Which of each pose's lidar candidates is its board: the rotation that most poses' normals
// agree on (within 3 deg), by trying every pair of poses and candidates; the static clutter's
// planes do not turn with the board, so they do not agree.
std::vector<int> ChooseBoards(const std::vector<Plane>& cam,
                              const std::vector<std::vector<Plane>>& cands) {
  constexpr double kAgreeDeg = 3.0;
  std::vector<int> best(cam.size(), -1);
  int best_count = 0;
  auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI;
  };
  for (size_t i = 0; i < cam.size(); ++i)
    for (size_t j = i + 1; j < cam.size(); ++j) {
      if (angle(cam[i].normal, cam[j].normal) < 10) continue;  // too alike to fix a rotation
      for (size_t a = 0; a < cands[i].size(); ++a)
        for (size_t b = 0; b < cands[j].size(); ++b) {
          const Eigen::Vector3d &li = cands[i][a].normal, &lj = cands[j][b].normal;
          if (std::abs(angle(li, lj) - angle(cam[i].normal, cam[j].normal)) > kAgreeDeg) continue;
          const Eigen::Matrix3d R = Kabsch(
              {li, lj, li.cross(lj).normalized()},
              {cam[i].normal, cam[j].normal, cam[i].normal.cross(cam[j].normal).normalized()});
          std::vector<int> pick(cam.size(), -1);
          int count = 0;
          for (size_t p = 0; p < cam.size(); ++p) {
            double closest = kAgreeDeg;
            for (size_t c = 0; c < cands[p].size(); ++c) {
              const double d = angle(R * cands[p][c].normal, cam[p].normal);
              if (d < closest) closest = d, pick[p] = static_cast<int>(c);
            }
            count += pick[p] >= 0;
          }
          if (count > best_count) best_count = count, best = pick;
        }
    }
  return best;
}

Rigid3 Solve(const std::vector<Plane>& cam, const std::vector<Plane>& lid,
             const std::vector<bool>& use) {
  std::vector<Eigen::Vector3d> from, to;
  for (size_t i = 0; i < cam.size(); ++i)
    if (use[i]) from.push_back(lid[i].normal), to.push_back(cam[i].normal);
  const Eigen::Matrix3d R = Kabsch(from, to);
  // n_c . (R c_l + t) = n_c . c_c for each pose: the lidar's board centre on the camera's plane.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < cam.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d& n = cam[i].normal;
    A += n * n.transpose();
    b += n * n.dot(cam[i].centre - R * lid[i].centre);
  }
  return Rigid3(Eigen::Quaterniond(R), A.ldlt().solve(b));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s DATASET INTRINSICS COLSxROWS SQUARE_M RESULT_OUT\n", argv[0]);
    return 2;
  }
  auto dataset = ReadDatasetManifest(argv[1]);
  auto k = ReadIntrinsics(argv[2]);
  if (!dataset || !k) {
    std::fprintf(stderr, "%s\n", (!dataset ? dataset.message() : k.message()).c_str());
    return 2;
  }
  cv::Size pattern;
  if (std::sscanf(argv[3], "%dx%d", &pattern.width, &pattern.height) != 2) return 2;
  const double square = std::atof(argv[4]);
  std::vector<Plane> cam, lid;
  std::vector<std::vector<Plane>> candidates;
  std::vector<std::string> ids;
  for (const PoseEntry& pose : dataset->poses) {
    auto image = ReadImage(dataset->Resolve(pose.image));
    auto scan = ReadScan(dataset->Resolve(pose.scans.at(0)));
    if (!image || !scan) continue;
    const auto c = CameraBoard(*image, *k, pattern, square);
    auto l = LidarBoards(*scan, dataset->target.board_width.value_or(0.61),
                         dataset->target.board_height.value_or(0.85));
    std::printf("%-8s camera board %s, %zu board-sized flat parts in the scan\n", pose.id.c_str(),
                c ? "found" : "NOT found", l.size());
    if (!c || l.empty()) continue;
    cam.push_back(*c);
    candidates.push_back(std::move(l));
    ids.push_back(pose.id);
  }
  const std::vector<int> chosen = ChooseBoards(cam, candidates);
  const std::vector<Plane> all_cam = cam;
  const std::vector<std::string> all_ids = ids;
  {
    std::vector<Plane> c2;
    std::vector<std::string> i2;
    for (size_t i = 0; i < cam.size(); ++i) {
      if (chosen[i] < 0) {
        std::printf("%-8s no flat part of the scan turns with the camera's board\n",
                    ids[i].c_str());
        continue;
      }
      c2.push_back(cam[i]);
      lid.push_back(candidates[i][static_cast<size_t>(chosen[i])]);
      i2.push_back(ids[i]);
    }
    cam.swap(c2);
    ids.swap(i2);
  }
  if (cam.size() < 3) return std::fprintf(stderr, "fewer than 3 poses\n"), 3;
  std::vector<bool> use(cam.size(), true);
  Rigid3 T = Solve(cam, lid, use);
  for (int round = 0; round < 2; ++round) {
    for (size_t i = 0; i < cam.size(); ++i) {
      const double angle =
          std::acos(std::clamp((T.rotation() * lid[i].normal).dot(cam[i].normal), -1.0, 1.0)) *
          180 / M_PI;
      const double distance = cam[i].normal.dot(T * lid[i].centre - cam[i].centre);
      if (round == 1)
        std::printf("%-8s normals %.2f deg apart, lidar board %.1f mm off the camera's plane%s\n",
                    ids[i].c_str(), angle, 1000 * distance, use[i] ? "" : "  (left out)");
      if (round == 0) use[i] = angle < 3.0 && std::abs(distance) < 0.05;
    }
    if (round == 0) T = Solve(cam, lid, use);
  }
  const Eigen::Vector3d t = T.translation();
  std::printf("T_camera_lidar translation %.4f %.4f %.4f m\n", t.x(), t.y(), t.z());
  // RINGCAL_BENCH_VERBOSE: where each pose's camera board falls in the scan, by the transform,
  // beside the scan's candidates.
  if (std::getenv("RINGCAL_BENCH_VERBOSE")) {
    const Rigid3 T_lidar_camera = T.Inverse();
    for (size_t i = 0; i < all_cam.size(); ++i) {
      const Eigen::Vector3d c = T_lidar_camera * all_cam[i].centre;
      std::printf("%-8s camera board at (%.2f %.2f %.2f) in the lidar frame; candidates:",
                  all_ids[i].c_str(), c.x(), c.y(), c.z());
      for (const Plane& p : candidates[i]) std::printf(" %.2f m off", (p.centre - c).norm());
      std::printf("\n");
    }
  }
  CalibrationResult r;
  r.T_camera_lidar = T;
  r.intrinsics = *k;
  for (size_t i = 0; i < ids.size(); ++i) r.poses.push_back({ids[i], use[i], 0, ""});
  const Status s = WriteResult(r, argv[5]);
  if (!s.ok()) return std::fprintf(stderr, "%s\n", s.message().c_str()), 2;
  return 0;
}
