#include "extrinsic/joint_refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>

#include "camera/circle_model.h"
#include "camera/circle_pose.h"
#include "camera/edge_correlation.h"
#include "camera/point_parameter_solver.h"
#include "extrinsic/joint_costs.h"
#include "geometry/rotation.h"

namespace ringcal::extrinsic {

namespace {

using joint::EdgeWithRadialCost;
using joint::GatherCovariance;
using joint::LidarCentreCost;
using joint::LidarNormalCost;
using joint::Whitening;

// Huber thresholds: the edge points' is the intrinsics refinement's, in pixels; the lidar's in
// its whitened units (sigmas), past which a circle counts as disagreeing rather than noisy.
constexpr double kEdgeHuberPx = 1.5;
constexpr double kLidarHuberSigmas = 3.0;
// Solves with the noise weights re-estimated from the residuals in between: the first starts
// from the closed-form circles, whose edge residuals overstate the noise; two more settle both
// weights (the third moves the intrinsics by far less than their 1-sigma on simulated sets).
constexpr int kWeightPasses = 3;
// The smallest lidar variance the whitening divides by, m^2 (centre) and rad^2 (normal): a
// rank-deficient or zero direction of a fit's covariance is not taken as exact.
constexpr double kMinCentreVariance = 1e-8;  // (0.1 mm)^2
constexpr double kMinNormalVariance = 1e-8;  // (0.1 mrad)^2
// A pose's lidar circle gives 5 equations: its centre's 3 and its normal's 2.
constexpr double kLidarResidualsPerPose = 5;
// The edge points' variance is never taken below this, px^2 per coordinate.
constexpr double kMinEdgeVariance = 1e-6;
// Eigenvalues of a test's covariance below this fraction of its largest count as zero.
constexpr double kRankTolerance = 1e-3;

Eigen::Vector4d Vector(const Intrinsics& k) {
  return Eigen::Vector4d(k.fx, k.fy, k.cx, k.cy);
}

// A pose's circle as the problem's unknowns (its centre, its normal's two angles, each edge
// point's angle on it) with the whitenings of the lidar's centre and normal.
struct CircleUnknowns {
  double c[3];
  double angles[2];
  std::vector<double> psi;
  Eigen::Vector3d lidar_normal;  // signed as the camera's (toward the camera)
  Eigen::Matrix3d centre_whitening, normal_whitening;
};

// The problem's unknowns and noise weights, solved in passes.
class JointProblem {
 public:
  JointProblem(const std::vector<JointPose>& poses, const JointOptions& o) : poses_(poses), o_(o) {}

  // The closed-form circles under `initial`, each edge point's angle on them, the whitenings.
  bool Start(const Intrinsics& initial, const Rigid3& T0, std::string* why) {
    kp_[0] = initial.fx;
    kp_[1] = o_.one_focal ? initial.fx : initial.fy;
    kp_[2] = initial.cx;
    kp_[3] = initial.cy;
    const Eigen::Matrix3d K0 = initial.K();
    states_.resize(poses_.size());
    for (size_t v = 0; v < poses_.size(); ++v) {
      const JointPose& p = poses_[v];
      const auto pose = ClosedFormRingPose(NormalisedConic(p.view.outer.Conic(), K0),
                                           NormalisedConic(p.view.inner.Conic(), K0),
                                           o_.outer_radius, o_.inner_radius);
      if (!pose) {
        *why = "pose " + p.view.id + ": its ellipses are not the image of a circle";
        return false;
      }
      if (!(p.lidar_centre_covariance.trace() > 0) || !(p.lidar_normal_covariance.trace() > 0)) {
        *why = "pose " + p.view.id + ": its lidar circle carries no covariance";
        return false;
      }
      CircleUnknowns& s = states_[v];
      for (int i = 0; i < 3; ++i) s.c[i] = pose->centre(i);
      NormalToAngles(pose->normal, s.angles);
      const double sign = (T0.RotationMatrix() * p.lidar_normal).dot(pose->normal) < 0 ? -1 : 1;
      s.lidar_normal = sign * p.lidar_normal;
      s.centre_whitening = Whitening(p.lidar_centre_covariance, kMinCentreVariance, false);
      s.normal_whitening = Whitening(p.lidar_normal_covariance, kMinNormalVariance, true);
      for (const auto* pts : {&p.view.outer_edges, &p.view.inner_edges}) {
        contours_.push_back({pts, p.view.outer.centre});
        for (const Eigen::Vector2d& u : *pts) {
          const Eigen::Vector2d x((u.x() - initial.cx) / initial.fx,
                                  (u.y() - initial.cy) / initial.fy);
          s.psi.push_back(CircleAngleOfRay(*pose, x));
        }
      }
    }
    R0_ = T0.RotationMatrix();
    t_[0] = T0.translation().x();
    t_[1] = T0.translation().y();
    t_[2] = T0.translation().z();
    // The first weights: the edges' spread about the closed-form circles (larger than their
    // noise) and the lidar fit's covariance as it is.
    double sum = 0;
    size_t n = 0;
    for (size_t v = 0; v < poses_.size(); ++v) {
      size_t j = 0;
      for (int ring = 0; ring < 2; ++ring)
        for (const Eigen::Vector2d& u : Edges(v, ring)) {
          double r[2];
          EdgeWithRadialCost(u, Radius(ring), o_.one_focal)(
              kp_, d_, states_[v].c, states_[v].angles, &states_[v].psi[j++], r);
          sum += r[0] * r[0] + r[1] * r[1];
          n += 2;
        }
    }
    edge_variance_ = std::max(kMinEdgeVariance, sum / std::max<size_t>(1, n));
    return true;
  }

  // One weighted solve. With `reweight`, the noise weights are then taken again from the
  // residuals; with `covariance`, that of (K, w, t) is computed. False (with why) when the
  // solver gives up.
  bool Solve(int max_iterations, bool reweight, bool covariance, std::string* why) {
    ceres::Problem problem;
    auto* ordering = new ceres::ParameterBlockOrdering;
    const double edge_weight = 1.0 / (edge_variance_ * edge_inflation_);
    const double lidar_scale = std::sqrt(lidar_scale2_);
    size_t n_camera = 0;
    for (size_t v = 0; v < poses_.size(); ++v) {
      CircleUnknowns& s = states_[v];
      size_t j = 0;
      for (int ring = 0; ring < 2; ++ring) {
        for (const Eigen::Vector2d& u : Edges(v, ring)) {
          problem.AddResidualBlock(
              new ceres::AutoDiffCostFunction<EdgeWithRadialCost, 2, 4, 2, 3, 2, 1>(
                  new EdgeWithRadialCost(u, Radius(ring), o_.one_focal)),
              new ceres::ScaledLoss(new ceres::HuberLoss(kEdgeHuberPx), edge_weight,
                                    ceres::TAKE_OWNERSHIP),
              kp_, d_, s.c, s.angles, &s.psi[j]);
          ordering->AddElementToGroup(&s.psi[j], 0);
          ++j;
        }
      }
      n_camera += 2 * j;
      ordering->AddElementToGroup(s.c, 1);
      ordering->AddElementToGroup(s.angles, 1);
    }
    for (size_t v = 0; v < poses_.size(); ++v) {
      CircleUnknowns& s = states_[v];
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<LidarCentreCost, 3, 3, 3, 3>(
              new LidarCentreCost{R0_, s.centre_whitening / lidar_scale, poses_[v].lidar_centre}),
          new ceres::HuberLoss(kLidarHuberSigmas), w_, t_, s.c);
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<LidarNormalCost, 3, 3, 2>(
              new LidarNormalCost{R0_, s.normal_whitening / lidar_scale, s.lidar_normal}),
          new ceres::HuberLoss(kLidarHuberSigmas), w_, s.angles);
    }
    ordering->AddElementToGroup(kp_, 1);
    ordering->AddElementToGroup(d_, 1);
    ordering->AddElementToGroup(w_, 1);
    ordering->AddElementToGroup(t_, 1);
    std::vector<int> held;
    if (o_.one_focal) held.push_back(1);
    if (o_.principal_point_held) held.insert(held.end(), {2, 3});
    if (!held.empty()) problem.SetManifold(kp_, new ceres::SubsetManifold(4, held));
    if (o_.radial_terms == 0)
      problem.SetParameterBlockConstant(d_);
    else if (o_.radial_terms == 1)
      problem.SetManifold(d_, new ceres::SubsetManifold(2, {1}));

    ceres::Solver::Summary summary;
    ceres::Solve(PointParameterSolverOptions(ordering, max_iterations), &problem, &summary);
    if (!summary.IsSolutionUsable() || !(kp_[0] > 0) || !(kp_[1] > 0)) {
      *why = "the joint refinement did not converge: " + summary.message;
      return false;
    }
    if (o_.one_focal) kp_[1] = kp_[0];
    if (reweight) {
      ceres::Problem::EvaluateOptions eval;
      eval.apply_loss_function = false;
      std::vector<double> residuals;
      problem.Evaluate(eval, nullptr, &residuals, nullptr, nullptr);
      const std::vector<double> camera(residuals.begin(), residuals.begin() + n_camera);
      double sum = 0;
      for (double r : camera) sum += r * r;
      edge_variance_ = std::max(kMinEdgeVariance, sum / std::max<size_t>(1, n_camera));
      edge_inflation_ = ContourResidualInflation(camera, contours_);
      // The lidar fit's covariance scaled by its residuals' chi-square over their degrees of
      // freedom: 5 a pose (centre 3, normal 2) less what the fit absorbs of them, the leverage.
      // The camera circles take a good part (their depth and tilt are the edges' weakest), so
      // counting only the transform's and the intrinsics' unknowns would overstate the
      // degrees of freedom and hide a lidar covariance too small.
      double chi2 = 0;
      for (size_t i = n_camera; i < residuals.size(); ++i)
        chi2 += residuals[i] * residuals[i] * lidar_scale2_;
      const double dof = LidarDegreesOfFreedom(problem);
      if (dof > 0) {
        lidar_ratio_ = std::sqrt(chi2 / dof);
        lidar_scale2_ = std::max(1.0, chi2 / dof);
      }
    }
    if (covariance) {
      ceres::Covariance::Options cov_options;
      ceres::Covariance cov(cov_options);
      const double* blocks[] = {kp_, d_, w_, t_};
      std::vector<std::pair<const double*, const double*>> pairs;
      for (int a = 0; a < 4; ++a)
        for (int b = a; b < 4; ++b) pairs.emplace_back(blocks[a], blocks[b]);
      if (!cov.Compute(pairs, &problem)) {
        *why =
            "the joint refinement's covariance could not be computed (the poses do not fix "
            "the intrinsics and the transform together)";
        return false;
      }
      GatherCovariance(cov, {kp_, d_, w_, t_}, {4, 2, 3, 3}, &covariance_);
    }
    return true;
  }

  // Sum over the poses of their lidar residuals' count less their leverage tr(J Sigma J^T), J
  // the whitened residuals' Jacobian in (w, t, the pose's circle), Sigma those unknowns'
  // covariance under the current weights. 0 when the covariance cannot be computed.
  double LidarDegreesOfFreedom(ceres::Problem& problem) {
    ceres::Covariance::Options cov_options;
    ceres::Covariance cov(cov_options);
    std::vector<std::pair<const double*, const double*>> pairs = {{w_, w_}, {w_, t_}, {t_, t_}};
    for (size_t v = 0; v < poses_.size(); ++v) {
      const CircleUnknowns& s = states_[v];
      for (const double* b : {s.c, s.angles}) {
        pairs.emplace_back(w_, b);
        pairs.emplace_back(t_, b);
      }
      pairs.emplace_back(s.c, s.c);
      pairs.emplace_back(s.c, s.angles);
      pairs.emplace_back(s.angles, s.angles);
    }
    if (!cov.Compute(pairs, &problem)) return 0;
    const double lidar_scale = std::sqrt(lidar_scale2_);
    double dof = 0;
    for (size_t v = 0; v < poses_.size(); ++v) {
      CircleUnknowns& s = states_[v];
      // Unknowns in the order w (3), t (3), c (3), angles (2).
      Eigen::Matrix<double, 11, 11> sigma;
      GatherCovariance(cov, {w_, t_, s.c, s.angles}, {3, 3, 3, 2}, &sigma);
      Eigen::Matrix<double, 6, 11> J = Eigen::Matrix<double, 6, 11>::Zero();
      double r[3];
      {
        ceres::AutoDiffCostFunction<LidarCentreCost, 3, 3, 3, 3> cost(
            new LidarCentreCost{R0_, s.centre_whitening / lidar_scale, poses_[v].lidar_centre});
        Eigen::Matrix<double, 3, 3, Eigen::RowMajor> jw, jt, jc;
        const double* params[] = {w_, t_, s.c};
        double* jacobians[] = {jw.data(), jt.data(), jc.data()};
        cost.Evaluate(params, r, jacobians);
        J.block<3, 3>(0, 0) = jw;
        J.block<3, 3>(0, 3) = jt;
        J.block<3, 3>(0, 6) = jc;
      }
      {
        ceres::AutoDiffCostFunction<LidarNormalCost, 3, 3, 2> cost(
            new LidarNormalCost{R0_, s.normal_whitening / lidar_scale, s.lidar_normal});
        Eigen::Matrix<double, 3, 3, Eigen::RowMajor> jw;
        Eigen::Matrix<double, 3, 2, Eigen::RowMajor> ja;
        const double* params[] = {w_, s.angles};
        double* jacobians[] = {jw.data(), ja.data()};
        cost.Evaluate(params, r, jacobians);
        J.block<3, 3>(3, 0) = jw;
        J.block<3, 2>(3, 9) = ja;
      }
      dof += kLidarResidualsPerPose - (J * sigma * J.transpose()).trace();
    }
    return dof;
  }

  // The rotation's perturbation folded into R0 (w = 0 again): the next solve starts there.
  void Recentre() {
    R0_ = R0_ * MatrixFromRotationVector(Eigen::Vector3d(w_[0], w_[1], w_[2]));
    w_[0] = w_[1] = w_[2] = 0;
  }

  Eigen::Vector4d K() const { return Eigen::Vector4d(kp_[0], kp_[1], kp_[2], kp_[3]); }
  Eigen::Vector2d Distortion() const { return Eigen::Vector2d(d_[0], d_[1]); }
  Rigid3 T() const {
    return Rigid3(
        NearestRotation(R0_ * MatrixFromRotationVector(Eigen::Vector3d(w_[0], w_[1], w_[2]))),
        Eigen::Vector3d(t_[0], t_[1], t_[2]));
  }
  const Eigen::Matrix<double, 12, 12>& covariance() const { return covariance_; }
  double edge_variance() const { return edge_variance_; }
  double edge_inflation() const { return edge_inflation_; }
  double lidar_ratio() const { return lidar_ratio_; }

 private:
  const std::vector<Eigen::Vector2d>& Edges(size_t v, int ring) const {
    return ring == 0 ? poses_[v].view.outer_edges : poses_[v].view.inner_edges;
  }
  double Radius(int ring) const { return ring == 0 ? o_.outer_radius : o_.inner_radius; }

  const std::vector<JointPose>& poses_;
  JointOptions o_;
  double kp_[4] = {0, 0, 0, 0};
  double d_[2] = {0, 0};  // k1, k2
  Eigen::Matrix3d R0_ = Eigen::Matrix3d::Identity();
  double w_[3] = {0, 0, 0}, t_[3] = {0, 0, 0};
  std::vector<CircleUnknowns> states_;
  std::vector<EdgeContour> contours_;
  double edge_variance_ = 1;  // px^2 per coordinate
  double edge_inflation_ = 1, lidar_scale2_ = 1, lidar_ratio_ = 1;
  Eigen::Matrix<double, 12, 12> covariance_ = Eigen::Matrix<double, 12, 12>::Zero();  // K, d, w, t
};

}  // namespace

bool JointOptions::Check(std::string* why) const {
  if (outer_radius > inner_radius && inner_radius > 0 && max_iterations >= 1 && radial_terms >= 0 &&
      radial_terms <= kMaxJointRadialTerms)
    return true;
  if (why)
    *why =
        "joint refinement options out of range (outer radius > inner radius > 0, 1+ iterations, "
        "0-" +
        std::to_string(kMaxJointRadialTerms) + " radial terms)";
  return false;
}

JointResult RefineIntrinsicsWithLidar(const std::vector<JointPose>& poses,
                                      const Intrinsics& initial, const Rigid3& T0,
                                      const JointOptions& o) {
  JointResult result;
  if (!o.Check(&result.verdict)) {
    result.code = ReasonCode::kBadOptions;
    return result;
  }
  if (static_cast<int>(poses.size()) < kMinJointPoses) {
    result.Refuse(ReasonCode::kTooFewPoses,
                  "the joint refinement needs " + std::to_string(kMinJointPoses) +
                      " poses or more, " + std::to_string(poses.size()) + " given");
    return result;
  }
  if (initial.HasDistortion()) {
    result.Refuse(ReasonCode::kUnsupported,
                  "the joint refinement takes a pinhole camera without distortion");
    return result;
  }
  JointProblem problem(poses, o);
  if (!problem.Start(initial, T0, &result.verdict)) return result;
  for (int pass = 0; pass < kWeightPasses; ++pass) {
    const bool last = pass + 1 == kWeightPasses;
    if (!problem.Solve(o.max_iterations, !last, last, &result.verdict)) return result;
    if (!last) problem.Recentre();
  }
  const Eigen::Vector4d k = problem.K();
  result.intrinsics = initial;
  result.intrinsics.fx = k(0);
  result.intrinsics.fy = k(1);
  result.intrinsics.cx = k(2);
  result.intrinsics.cy = k(3);
  if (o.radial_terms > 0)
    result.intrinsics.distortion = {problem.Distortion()(0), problem.Distortion()(1), 0, 0};
  result.T_camera_lidar = problem.T();
  const Eigen::Matrix<double, 12, 12>& covariance = problem.covariance();
  result.intrinsics_covariance = covariance.topLeftCorner<4, 4>();
  if (o.one_focal) {  // fy is fx
    result.intrinsics_covariance.row(1) = result.intrinsics_covariance.row(0);
    result.intrinsics_covariance.col(1) = result.intrinsics_covariance.col(0);
  }
  for (int i = 0; i < 4; ++i)
    result.intrinsics_sigma(i) = std::sqrt(std::max(0.0, result.intrinsics_covariance(i, i)));
  for (int i = 0; i < 2; ++i)
    result.distortion_sigma(i) = std::sqrt(std::max(0.0, covariance(4 + i, 4 + i)));
  result.covariance = covariance.bottomRightCorner<6, 6>();
  result.edge_rms_px = std::sqrt(2 * problem.edge_variance());
  result.edge_inflation = problem.edge_inflation();
  result.lidar_scale = problem.lidar_ratio();
  result.poses = static_cast<int>(poses.size());
  result.Accept();
  return result;
}

double DifferenceStatistic(const Eigen::Vector4d& d, const Eigen::Matrix4d& covariance, int* dof) {
  // The pseudo-inverse over the directions the covariance does not (almost) vanish in: a held
  // intrinsic, one-focal's fy repeating fx, or for Hausman's test a direction the lidar does not
  // sharpen (the difference of two estimated covariances need not even be positive definite)
  // carries no test.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(0.5 * (covariance + covariance.transpose()));
  const double largest = eig.eigenvalues().maxCoeff();
  double statistic = 0;
  *dof = 0;
  for (int i = 0; i < 4; ++i) {
    if (!(eig.eigenvalues()(i) > kRankTolerance * largest)) continue;
    statistic += std::pow(eig.eigenvectors().col(i).dot(d), 2) / eig.eigenvalues()(i);
    ++*dof;
  }
  return statistic;
}

double HausmanStatistic(const Intrinsics& rings, const Eigen::Matrix4d& cov_rings,
                        const Intrinsics& joint, const Eigen::Matrix4d& cov_joint, int* dof) {
  Eigen::Matrix4d V = cov_rings - cov_joint;
  for (int i = 0; i < 4; ++i)  // held intrinsics take no part
    if (!(cov_rings(i, i) > 0)) V.row(i).setZero(), V.col(i).setZero();
  return DifferenceStatistic(Vector(joint) - Vector(rings), V, dof);
}

}  // namespace ringcal::extrinsic
