#include "extrinsic/refine.h"

#include <ceres/ceres.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "extrinsic/point_cost.h"
#include "geometry/rotation.h"

namespace ringcal::extrinsic {

bool RefineOptions::Check(std::string* why) const {
  if (points_per_circle >= 8 && max_rounds >= 1 && iterations_per_round >= 1 && tukey_c > 0 &&
      min_scale > 0)
    return true;
  if (why)
    *why = "refinement options out of range (8+ points a circle, 1+ rounds, positive scales)";
  return false;
}

namespace {

class CancelCallback : public ceres::IterationCallback {
 public:
  explicit CancelCallback(const std::atomic<bool>* cancel) : cancel_(cancel) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return cancel_ && cancel_->load() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const std::atomic<bool>* cancel_;
};

struct Match {
  size_t pose;
  Eigen::Vector3d lidar, camera;
};

// Each lidar circle point, under T, is matched to its nearest point on the same pose's camera
// circle. The paper matches to the nearest of m sampled camera points; the exact nearest point is
// that scheme's limit and leaves no residual from the sampling (with m = 36 the points are 4 cm
// apart on the hole's circle, which alone left residuals of up to 2 cm).
Eigen::Vector3d NearestOnCircle(const Circle3& c, const Eigen::Vector3d& x) {
  const Eigen::Vector3d n = c.normal.normalized();
  Eigen::Vector3d in_plane = x - c.centre;
  in_plane -= in_plane.dot(n) * n;
  if (in_plane.norm() < 1e-12) in_plane = n.unitOrthogonal();
  return c.centre + c.radius * in_plane.normalized();
}

std::vector<Match> MatchPoints(const std::vector<PosePair>& poses, const Rigid3& T, int m) {
  std::vector<Match> matches;
  for (size_t i = 0; i < poses.size(); ++i)
    for (const Eigen::Vector3d& l : SampleCircle(poses[i].lidar, m))
      matches.push_back({i, l, NearestOnCircle(poses[i].camera, T * l)});
  return matches;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

std::vector<double> PoseResiduals(const std::vector<PosePair>& poses, const Rigid3& T, int m) {
  std::vector<double> sum(poses.size(), 0.0);
  std::vector<int> count(poses.size(), 0);
  for (const Match& mt : MatchPoints(poses, T, m)) {
    sum[mt.pose] += (mt.camera - T * mt.lidar).squaredNorm();
    ++count[mt.pose];
  }
  for (size_t i = 0; i < sum.size(); ++i) sum[i] = count[i] ? std::sqrt(sum[i] / count[i]) : 0.0;
  return sum;
}

RefineSummary RefineExtrinsic(const std::vector<PosePair>& poses, const Rigid3& initial,
                              const RefineOptions& o, const std::atomic<bool>* cancel,
                              const ProgressFn& progress) {
  RefineSummary s;
  s.T_camera_lidar = initial;
  std::string why;
  if (!o.Check(&why)) {
    s.message = why;
    return s;
  }
  if (poses.size() < 2) {
    s.message = "the refinement needs 2 poses at least";
    return s;
  }
  Rigid3 T = initial;
  std::vector<double> weights;
  double scale = 0;
  CancelCallback callback(cancel);
  for (int round = 0; round < o.max_rounds; ++round) {
    if (cancel && cancel->load()) {
      s.cancelled = true;
      s.message = "cancelled";
      return s;
    }
    if (progress)
      progress("refining, round " + std::to_string(round + 1),
               static_cast<double>(round) / o.max_rounds);
    const std::vector<Match> matches = MatchPoints(poses, T, o.points_per_circle);
    // Noise scale from the residuals' median (for 3D Gaussian residuals the median norm is
    // 1.538 sigma), then Tukey weights.
    std::vector<double> norms;
    norms.reserve(matches.size());
    for (const Match& m : matches) norms.push_back((m.camera - T * m.lidar).norm());
    scale = std::max(o.min_scale, Median(norms) / 1.538);
    weights.assign(matches.size(), 0.0);
    for (size_t k = 0; k < matches.size(); ++k) {
      const double u = norms[k] / (o.tukey_c * scale);
      weights[k] = u < 1 ? (1 - u * u) * (1 - u * u) : 0.0;
    }
    double pose[7] = {T.rotation().x(),   T.rotation().y(),    T.rotation().z(),
                      T.rotation().w(),   T.translation().x(), T.translation().y(),
                      T.translation().z()};
    ceres::Problem problem;
    for (size_t k = 0; k < matches.size(); ++k) {
      if (weights[k] <= 0) continue;
      problem.AddResidualBlock(
          MatchedPointCost::Create(matches[k].lidar, matches[k].camera, std::sqrt(weights[k])),
          nullptr, pose);
    }
    if (problem.NumResidualBlocks() < 6) {
      s.message = "too few consistent points between the camera and lidar circles";
      return s;
    }
    problem.SetManifold(
        pose,
        new ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = o.iterations_per_round;
    options.callbacks.push_back(&callback);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (summary.termination_type == ceres::USER_FAILURE) {
      s.cancelled = true;
      s.message = "cancelled";
      return s;
    }
    if (!summary.IsSolutionUsable()) {
      s.message = "the refinement failed: " + summary.message;
      return s;
    }
    const Rigid3 next(Eigen::Quaterniond(pose[3], pose[0], pose[1], pose[2]),
                      Eigen::Vector3d(pose[4], pose[5], pose[6]));
    const bool done = TranslationDistance(next, T) < o.converged_translation &&
                      RotationDistance(next, T) < o.converged_rotation;
    T = next;
    s.rounds = round + 1;
    if (done) break;
  }
  s.T_camera_lidar = T;
  s.scale = scale;
  s.pose_rms = PoseResiduals(poses, T, o.points_per_circle);
  // Mean robust weight per pose under the final transform and scale.
  s.pose_weight.assign(poses.size(), 0.0);
  std::vector<int> count(poses.size(), 0);
  for (const Match& m : MatchPoints(poses, T, o.points_per_circle)) {
    const double u = (m.camera - T * m.lidar).norm() / (o.tukey_c * scale);
    s.pose_weight[m.pose] += u < 1 ? (1 - u * u) * (1 - u * u) : 0.0;
    ++count[m.pose];
  }
  for (size_t i = 0; i < poses.size(); ++i) s.pose_weight[i] /= std::max(1, count[i]);
  s.usable = true;
  return s;
}

bool ExtrinsicCovariance(const std::vector<PosePair>& poses, const Rigid3& T,
                         const std::vector<double>& weights, double camera_scale_sigma,
                         Eigen::Matrix<double, 6, 6>* cov) {
  // Per pose: the centre residual e_c = c_cam - (R c_lid + t) and the normal residual
  // e_n = n_cam - R n_lid scaled by r / sqrt(2) (what a tilt moves the circle's points by, RMS).
  // With R = R0 exp([w]x): d(R x)/dw = -R0 [x]x, d/dt = I.
  const Eigen::Matrix3d R = T.RotationMatrix();
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  double sum2 = 0, wsum = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (w <= 0) continue;
    const PosePair& p = poses[i];
    const double k = p.lidar.radius / std::sqrt(2.0);
    Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Zero();  // d(prediction)/d(w, t)
    J.block<3, 3>(0, 0) = -R * Skew(p.lidar.centre);
    J.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
    J.block<3, 3>(3, 0) = -k * R * Skew(p.lidar.normal);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = p.camera.centre - T * p.lidar.centre;
    e.tail<3>() = k * (p.camera.normal - R * p.lidar.normal);
    H += w * J.transpose() * J;
    sum2 += w * e.squaredNorm();
    wsum += w;
  }
  // Degrees of freedom: 3 per centre and 2 per normal, less the 6 of the transform.
  const double dof = 5.0 * wsum - 6.0;
  if (dof <= 0) return false;
  const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(H);
  if (!lu.isInvertible()) return false;
  *cov = (sum2 / dof) * lu.inverse();
  // Camera centres all scaled by (1 + b): t moves by b times the weighted mean camera centre.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < poses.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (w > 0) mean += w * poses[i].camera.centre / wsum;
  }
  cov->block<3, 3>(3, 3) += camera_scale_sigma * camera_scale_sigma * mean * mean.transpose();
  return cov->allFinite();
}

}  // namespace ringcal::extrinsic
