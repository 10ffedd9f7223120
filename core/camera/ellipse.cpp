#include "camera/ellipse.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace ringcal {

Eigen::Vector2d Ellipse::PointAt(double phi) const {
  const double c = std::cos(angle), s = std::sin(angle);
  const double x = a * std::cos(phi), y = b * std::sin(phi);
  return centre + Eigen::Vector2d(c * x - s * y, s * x + c * y);
}

Eigen::Matrix3d Ellipse::Conic() const {
  // In the ellipse's own axes: x^2/a^2 + y^2/b^2 - 1 = 0; then rotate and translate.
  const Eigen::Matrix3d D = Eigen::Vector3d(1 / (a * a), 1 / (b * b), -1).asDiagonal();
  Eigen::Matrix3d T;  // pixel -> ellipse frame
  const double c = std::cos(angle), s = std::sin(angle);
  T << c, s, -(c * centre.x() + s * centre.y()), -s, c, -(-s * centre.x() + c * centre.y()), 0, 0,
      1;
  Eigen::Matrix3d C = T.transpose() * D * T;
  const double det = C.determinant();
  return C / std::cbrt(-det);
}

double Ellipse::Distance(const Eigen::Vector2d& p, double* phi_out) const {
  // Nearest point by Newton on the parameter, from the point's own angle: at most
  // kNearestIterations steps, until a step (rad) below kNearestStep.
  constexpr int kNearestIterations = 20;
  constexpr double kNearestStep = 1e-12;
  const double c = std::cos(angle), s = std::sin(angle);
  const Eigen::Vector2d d = p - centre;
  const double x = c * d.x() + s * d.y(), y = -s * d.x() + c * d.y();
  double phi = std::atan2(a * y, b * x);
  for (int it = 0; it < kNearestIterations; ++it) {
    const double cp = std::cos(phi), sp = std::sin(phi);
    const double ex = a * cp - x, ey = b * sp - y;
    const double f = -ex * a * sp + ey * b * cp;  // d/dphi of half the squared distance
    const double df = (a * a * sp * sp + b * b * cp * cp) - ex * a * cp - ey * b * sp;
    if (std::abs(df) < 1e-15) break;
    const double step = f / df;
    phi -= step;
    if (std::abs(step) < kNearestStep) break;
  }
  if (phi_out) *phi_out = phi;
  return std::hypot(a * std::cos(phi) - x, b * std::sin(phi) - y);
}

double ArcCoverage(const Ellipse& e, const std::vector<Eigen::Vector2d>& points) {
  if (points.empty()) return 0;
  std::vector<double> phi;
  phi.reserve(points.size());
  for (const auto& p : points) {
    double f = 0;
    e.Distance(p, &f);
    phi.push_back(std::remainder(f, 2 * M_PI));
  }
  std::sort(phi.begin(), phi.end());
  double gap = phi.front() + 2 * M_PI - phi.back();
  for (size_t i = 1; i < phi.size(); ++i) gap = std::max(gap, phi[i] - phi[i - 1]);
  return 2 * M_PI - gap;
}

Eigen::Matrix3d NormalisedConic(const Eigen::Matrix3d& pixel_conic, const Eigen::Matrix3d& K) {
  Eigen::Matrix3d C = K.transpose() * pixel_conic * K;
  const double det = C.determinant();
  return C / std::cbrt(-det);
}

}  // namespace ringcal
