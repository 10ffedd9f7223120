#include "camera/ellipse_bias.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ringcal {

namespace {

using Vector5d = Eigen::Matrix<double, 5, 1>;
using Matrix5d = Eigen::Matrix<double, 5, 5>;
using Matrix25d = Eigen::Matrix<double, 2, 5>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Jacobian of x(phi) over the ellipse (g: cx, cy, a, b, angle) and over phi (h).
void ModelJacobian(const double* e, double phi, Matrix25d* g, Eigen::Vector2d* h) {
  const double c = std::cos(e[4]), s = std::sin(e[4]);
  const double cp = std::cos(phi), sp = std::sin(phi);
  const double x = e[2] * cp, y = e[3] * sp;
  *g << 1, 0, c * cp, -s * sp, -s * x - c * y,  //
      0, 1, s * cp, c * sp, c * x - s * y;
  *h << -c * e[2] * sp - s * e[3] * cp, -s * e[2] * sp + c * e[3] * cp;
}

// Hessians of the two coordinates of x(phi) over (cx, cy, a, b, angle, phi).
void ModelHessians(const double* e, double phi, Matrix6d* hx, Matrix6d* hy) {
  const double c = std::cos(e[4]), s = std::sin(e[4]);
  const double cp = std::cos(phi), sp = std::sin(phi);
  const double x = e[2] * cp, y = e[3] * sp;
  const Eigen::Vector2d rotated(c * x - s * y, s * x + c * y);  // R [x, y]
  Eigen::Vector2d second[6][6];
  for (auto& row : second)
    for (auto& v : row) v.setZero();
  second[2][4] = cp * Eigen::Vector2d(-s, c);
  second[2][5] = -sp * Eigen::Vector2d(c, s);
  second[3][4] = sp * Eigen::Vector2d(-c, -s);
  second[3][5] = cp * Eigen::Vector2d(-s, c);
  second[4][4] = -rotated;
  second[4][5] = Eigen::Vector2d(s * e[2] * sp - c * e[3] * cp, -c * e[2] * sp - s * e[3] * cp);
  second[5][5] = -rotated;
  for (int p = 0; p < 6; ++p)
    for (int q = p; q < 6; ++q) {
      (*hx)(p, q) = (*hx)(q, p) = second[p][q].x();
      (*hy)(p, q) = (*hy)(q, p) = second[p][q].y();
    }
}

// Pseudo-inverse of a symmetric positive semi-definite matrix, dropping directions whose
// eigenvalue is negligible against the largest.
Matrix5d PseudoInverse(const Matrix5d& m) {
  Eigen::SelfAdjointEigenSolver<Matrix5d> eig(m);
  const Vector5d values = eig.eigenvalues();
  Vector5d inverse = Vector5d::Zero();
  for (int i = 0; i < 5; ++i)
    if (values(i) > 1e-9 * values.maxCoeff()) inverse(i) = 1 / values(i);
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

Vector5d GeometricEllipseFitBias(const double* e, const std::vector<double>& phi,
                                 const std::vector<Eigen::Vector2d>& points) {
  const size_t n = points.size();
  if (n <= 5 || phi.size() != n) return Vector5d::Zero();
  // J^T J = [A B; B^T D] with D diagonal (each point parameter moves one point only); the
  // ellipse block of its inverse is the inverse of the Schur complement S = A - B D^-1 B^T.
  std::vector<Matrix25d> g(n);
  std::vector<Eigen::Vector2d> h(n);
  std::vector<Vector5d> b(n);
  std::vector<double> d(n);
  Matrix5d S = Matrix5d::Zero();
  double rss = 0;
  for (size_t i = 0; i < n; ++i) {
    ModelJacobian(e, phi[i], &g[i], &h[i]);
    b[i] = g[i].transpose() * h[i];
    d[i] = std::max(h[i].squaredNorm(), 1e-12);
    S += g[i].transpose() * g[i] - b[i] * b[i].transpose() / d[i];
    const double c = std::cos(e[4]), s = std::sin(e[4]);
    const double x = e[2] * std::cos(phi[i]), y = e[3] * std::sin(phi[i]);
    rss += (points[i] - Eigen::Vector2d(e[0] + c * x - s * y, e[1] + s * x + c * y)).squaredNorm();
  }
  const Matrix5d Si = PseudoInverse(S);
  const double sigma2 = rss / static_cast<double>(n - 5);  // n + 5 parameters, 2n residuals
  // J^T t with t_k = tr(Sigma H_k), Sigma's block over (ellipse, phi_i) built from Si.
  Vector5d reduced = Vector5d::Zero();  // v_e - B D^-1 v_phi
  for (size_t i = 0; i < n; ++i) {
    Matrix6d sigma;
    const Vector5d cross = -Si * b[i] / d[i];
    sigma.topLeftCorner<5, 5>() = Si;
    sigma.topRightCorner<5, 1>() = cross;
    sigma.bottomLeftCorner<1, 5>() = cross.transpose();
    sigma(5, 5) = 1 / d[i] + b[i].dot(Si * b[i]) / (d[i] * d[i]);
    Matrix6d hx, hy;
    ModelHessians(e, phi[i], &hx, &hy);
    const Eigen::Vector2d t((sigma.array() * hx.array()).sum(), (sigma.array() * hy.array()).sum());
    const Vector5d ve = g[i].transpose() * t;
    const double vphi = h[i].dot(t);
    reduced += ve - b[i] * vphi / d[i];
  }
  return -0.5 * sigma2 * Si * reduced;
}

}  // namespace ringcal
