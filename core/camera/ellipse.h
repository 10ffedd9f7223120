// Ellipses in the image: centre, semi-axes, angle, and the conic matrix (paper eq. 9).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ringcal {

struct Ellipse {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // pixels
  double a = 0, b = 0;                               // semi-axes, a >= b, pixels
  double angle = 0;                                  // rad, of the a axis from the image x axis
  double rms = 0;  // RMS geometric distance of the fitted points, pixels

  Eigen::Vector2d PointAt(double phi) const;
  // C with [x y 1] C [x y 1]^T = 0 on the ellipse, normalised to det(C) = -1 (eq. 9's Q with
  // fx = fy = 1; see NormalisedConic for the camera's own units).
  Eigen::Matrix3d Conic() const;
  // Geometric distance of p to the ellipse (pixels), and the parameter of its nearest point.
  double Distance(const Eigen::Vector2d& p, double* phi = nullptr) const;
};

// The part of the ellipse that `points` follow: the span (rad, 0 to 2 pi) of their nearest
// ellipse points' parameters, 2 pi less the widest gap between neighbours.
double ArcCoverage(const Ellipse& e, const std::vector<Eigen::Vector2d>& points);

// The conic of an ellipse given in pixels, expressed in normalised image coordinates
// (x = (u - cx) / fx, y = (v - cy) / fy): K^T C K, normalised to det = -1.
Eigen::Matrix3d NormalisedConic(const Eigen::Matrix3d& pixel_conic, const Eigen::Matrix3d& K);

}  // namespace ringcal
