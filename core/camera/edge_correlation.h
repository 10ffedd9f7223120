// Neighbouring sub-pixel edge points are not independent: the samples along the normals of an
// ellipse sit closer than a pixel apart on a small ring and read the same interpolated pixels,
// so their errors are correlated along the contour. A covariance that counts every point as an
// independent measurement is then too small by the factor this measures.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ringcal {

// The variance inflation 1 + 2 sum_k rho_k of the mean of a correlated sequence, rho_k the lag-k
// autocorrelation pooled over `sequences` (each one contour's signed residuals in order, its own
// mean removed), summed while it stays positive (at most 50 lags). 1 for uncorrelated errors;
// never below 1.
double CorrelatedNoiseInflation(const std::vector<std::vector<double>>& sequences);

// One contour of edge points (in order along it) and a point inside it: its residuals are signed
// by the direction away from that point.
struct EdgeContour {
  const std::vector<Eigen::Vector2d>* points = nullptr;
  Eigen::Vector2d inside = Eigen::Vector2d::Zero();
};

// The inflation of a fit whose residuals are 2-vectors, one per edge point, the contours' points
// in turn (as the fit added them). 1 when the sizes do not match.
double ContourResidualInflation(const std::vector<double>& residuals,
                                const std::vector<EdgeContour>& contours);

}  // namespace ringcal
