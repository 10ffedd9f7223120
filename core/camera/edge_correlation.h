// Neighbouring sub-pixel edge points are not independent: the samples along the normals of an
// ellipse sit closer than a pixel apart on a small ring and read the same interpolated pixels,
// so their errors are correlated along the contour. A covariance that counts every point as an
// independent measurement is then too small by the factor this measures.
#pragma once

#include <vector>

namespace ringcal {

// The variance inflation 1 + 2 sum_k rho_k of the mean of a correlated sequence, rho_k the lag-k
// autocorrelation pooled over `sequences` (each one contour's signed residuals in order, its own
// mean removed), summed while it stays positive (at most 50 lags). 1 for uncorrelated errors;
// never below 1.
double CorrelatedNoiseInflation(const std::vector<std::vector<double>>& sequences);

}  // namespace ringcal
