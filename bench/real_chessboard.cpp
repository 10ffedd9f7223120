// The chessboard target on a real recording (docs/real-data): the whole calibration as
// `ringcal calibrate` runs it (Session), every pose's verdict and residual, leave-one-out, and
// the agreement of two halves of the poses solved apart (the first half of the manifest's poses
// against the second), with no ground truth.
//   ringcal_bench_real_chessboard DATASET
// For ../shared/realdata/acfr-vlp16 the dataset is tests/data/acfr-vlp16/dataset.yaml beside a
// copy of its images/ and pcd/ (docs/real-data/README.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/quiet_libraries.h"
#include "extrinsic/matches.h"
#include "geometry/rotation.h"
#include "io/intrinsics_io.h"
#include "pipeline/board_pose.h"
#include "pipeline/session.h"

using namespace ringcal;

namespace {

std::optional<CalibrationResult> SolveWithout(pipeline::Session& s, size_t from, size_t to) {
  for (size_t i = 0; i < s.poses().size(); ++i) {
    s.Accept(s.poses()[i].id);
    if (i >= from && i < to) s.Reject(s.poses()[i].id, "the other half");
  }
  const auto out = s.Solve();
  if (!out.result) return std::nullopt;
  return out.result;
}

// How the camera file fared on the corners of the poses the last solve took.
void PrintRefit(const char* what, const pipeline::Session& s) {
  const auto& r = s.corner_refit();
  if (!r || !r->usable) return;
  const Intrinsics& k = s.intrinsics();
  std::printf(
      "%scamera file against %d images' corners: F %.1f (at most %.1f)%s fx %.1f fy %.1f "
      "cx %.1f cy %.1f\n",
      what, r->views, r->statistic, r->limit, r->StartRejected() ? ", refitted:" : ", kept:", k.fx,
      k.fy, k.cx, k.cy);
}

void PrintSigma(const char* what, const CalibrationResult& r) {
  if (!r.covariance) return;
  const auto& c = *r.covariance;
  std::printf("%s1-sigma: rotation %.3f %.3f %.3f deg, translation %.2f %.2f %.2f mm\n", what,
              std::sqrt(c(0, 0)) * 180 / M_PI, std::sqrt(c(1, 1)) * 180 / M_PI,
              std::sqrt(c(2, 2)) * 180 / M_PI, 1000 * std::sqrt(c(3, 3)), 1000 * std::sqrt(c(4, 4)),
              1000 * std::sqrt(c(5, 5)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DATASET\n", argv[0]);
    return 2;
  }
  QuietThirdPartyLogging();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  auto session = pipeline::Session::Open(argv[1], {}, {}, &warnings);
  if (!session) {
    std::fprintf(stderr, "%s\n", session.message().c_str());
    return 2;
  }
  session->Detect();
  const auto t1 = std::chrono::steady_clock::now();
  const auto all = session->Solve();
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("detection %.2f s, solve with leave-one-out %.2f s\n",
              std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
  if (!all.result) {
    std::printf("not solved: %s\n", all.summary.message.c_str());
    return 3;
  }
  int used = 0;
  std::printf("%-8s %5s %8s %8s %8s %9s  %s\n", "pose", "used", "rms[mm]", "edge[mm]", "loo[mm]",
              "loo[deg]", "verdict");
  for (size_t i = 0; i < session->poses().size(); ++i) {
    const pipeline::PoseState& p = session->poses()[i];
    const PoseOutcome& o = all.result->poses[i];
    const auto v = std::find_if(all.summary.poses.begin(), all.summary.poses.end(),
                                [&](const extrinsic::PoseVerdict& x) { return x.id == p.id; });
    const bool in = v != all.summary.poses.end();
    used += o.used;
    std::printf("%-8s %5s %8.2f %8.2f %8.2f %9.3f  %s\n", p.id.c_str(), o.used ? "yes" : "no",
                1000 * o.residual_rms, 1000 * p.lidar.border_rms,
                in ? 1000 * v->loo_translation : NAN, in ? v->loo_rotation * 180 / M_PI : NAN,
                o.used ? "ok" : o.reason.c_str());
  }
  const Eigen::Vector3d t = all.result->T_camera_lidar.translation();
  std::printf("used %d of %zu poses; translation %.4f %.4f %.4f m, residual %.2f mm\n", used,
              session->poses().size(), t.x(), t.y(), t.z(), 1000 * all.result->residual_rms);
  PrintSigma("", *all.result);
  PrintRefit("", *session);
  std::vector<extrinsic::PosePair> pairs;
  for (const pipeline::PoseState& p : session->poses())
    if (p.Usable()) pairs.push_back(pipeline::BoardPair(p));
  std::printf("edges: the lidar's lie %.2f mrad of their range outside the camera's outline\n",
              1000 * extrinsic::EdgeOffset(pairs, all.result->T_camera_lidar));
  // Where each pose's lidar board lies against the camera's under the result: the mean signed
  // distance of its points from the camera's plane (+: toward the sensors), and of its edge
  // points from the camera board's outline (+: outside it).
  const Rigid3 T = all.result->T_camera_lidar;
  std::printf("%-8s %10s %10s\n", "pose", "plane[mm]", "edges[mm]");
  for (const pipeline::PoseState& p : session->poses()) {
    if (!p.Usable()) continue;
    double plane = 0, edge = 0;
    for (const Eigen::Vector3d& q : p.lidar.board_points)
      plane += p.camera.normal.dot(T * q - p.camera.centre) / p.lidar.board_points.size();
    const Rigid3 T_board_lidar = p.board_camera.T_camera_board.Inverse() * T;
    const double hw = session->dataset().target.board_width.value_or(0) / 2;
    const double hh = session->dataset().target.board_height.value_or(0) / 2;
    for (const lidar::BorderPoint& b : p.lidar.border) {
      const Eigen::Vector3d q = T_board_lidar * b.point;
      edge += std::max(std::abs(q.x()) - hw, std::abs(q.y()) - hh) / p.lidar.border.size();
    }
    std::printf("%-8s %10.2f %10.2f\n", p.id.c_str(), 1000 * plane, 1000 * edge);
  }
  const size_t n = session->poses().size(), half = n / 2;
  const auto first = SolveWithout(*session, half, n);
  PrintRefit("first half's ", *session);
  const auto second = SolveWithout(*session, 0, half);
  PrintRefit("second half's ", *session);
  if (!first || !second) {
    std::printf("a half could not be solved\n");
    return 3;
  }
  // The same halves with the camera's intrinsics refitted on all the images given to both, as a
  // user who ran `ringcal intrinsics` on the whole recording would.
  std::optional<CalibrationResult> first_shared, second_shared;
  if (session->CornersRefitUsed()) {
    for (const pipeline::PoseState& p : session->poses()) session->Accept(p.id);
    session->Solve();
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("ringcal-bench-real-" + std::to_string(getpid()) + ".yaml");
    if (WriteIntrinsicsOpenCv(session->intrinsics(), file).ok()) {
      pipeline::SessionOptions given;
      given.camera_model = IntrinsicsSource::kGiven;
      auto shared = pipeline::Session::Open(argv[1], file, given, &warnings);
      if (shared) {
        first_shared = SolveWithout(*shared, half, n);
        second_shared = SolveWithout(*shared, 0, half);
      }
      std::filesystem::remove(file);
    }
  }
  for (const CalibrationResult* h : {&*first, &*second}) {
    const Eigen::Vector3d th = h->T_camera_lidar.translation();
    const Eigen::Vector3d rv = RotationVectorFromMatrix(T.RotationMatrix().transpose() *
                                                        h->T_camera_lidar.RotationMatrix());
    std::printf("half: translation %.4f %.4f %.4f m, rotation from all's %.3f %.3f %.3f deg\n",
                th.x(), th.y(), th.z(), rv.x() * 180 / M_PI, rv.y() * 180 / M_PI,
                rv.z() * 180 / M_PI);
    PrintSigma("  half's ", *h);
  }
  std::printf("halves (poses 1-%zu against %zu-%zu): %.1f mm, %.3f deg apart\n", half, half + 1, n,
              1000 * TranslationDistance(first->T_camera_lidar, second->T_camera_lidar),
              RotationDistance(first->T_camera_lidar, second->T_camera_lidar) * 180 / M_PI);
  if (first_shared && second_shared)
    std::printf(
        "halves with the intrinsics refitted on all %zu images: %.1f mm, %.3f deg apart\n", n,
        1000 * TranslationDistance(first_shared->T_camera_lidar, second_shared->T_camera_lidar),
        RotationDistance(first_shared->T_camera_lidar, second_shared->T_camera_lidar) * 180 / M_PI);
  return 0;
}
